// Load: INFILE's objects, from a key file alone or from a scene file's lines.
#include "planned_objects.hpp"

#include <algorithm>
#include <filesystem>
#include <ostream>
#include <regex>
#include <stdexcept>
#include <utility>

#include "keyframe/base/input_file.hpp"
#include "keyframe/base/number_format.hpp"
#include "keyframe/base/report.hpp"
#include "keyframe/input/gltf_mesh.hpp"
#include "keyframe/input/raw_keyframes.hpp"
#include "keyframe/input/scene_file.hpp"
#include "keyframe/motion/rotation_curve.hpp"
#include "keyframe/motion/timing_warnings.hpp"
#include "keyframe/motion/translation_curve.hpp"

namespace keyframe::internal {

namespace {

// One key file's text, parsed and validated into the object's track, with its timing
// warnings in `diagnostics`. False when it has errors.
bool read_keys(const std::string& text, const AnimationOptions& options, Diagnostics& diagnostics,
               PlannedObject& object) {
  const RawKeyframes raw = parse_keyframes(text, diagnostics);
  // Validating what failed to parse would only add confusing follow-on errors.
  if (!diagnostics.has_errors()) object.track = build_track(raw, options.track, diagnostics);
  if (object.track) {
    warn_about_close_keys(raw, *object.track, options.fps, diagnostics);
    warn_about_last_key(raw, *object.track, options.fps, diagnostics);
  }
  return object.track.has_value();
}

// A path as a scene file writes it: relative to the scene file's folder.
std::string scene_relative(const std::string& scene_path, const std::string& written) {
  const std::filesystem::path path(written);
  if (path.is_absolute()) return written;
  return (std::filesystem::path(scene_path).parent_path() / path).lexically_normal().string();
}

// A file a scene file's line names, read by `read` and listed in plan.inputs; an error
// at the name's place when it cannot be read (nothing returned).
template <class Read>
auto read_named(const ScenePath& named, const std::string& scene_path, const std::string& what,
                PlannedAnimation& plan, Diagnostics& scene, Read read)
    -> std::optional<decltype(read(std::string()))> {
  const std::string path = scene_relative(scene_path, named.path);
  plan.inputs.push_back({path, what});
  try {
    return read(path);
  } catch (const std::runtime_error& e) {
    scene.error(named.where, e.what());
    return std::nullopt;
  }
}

// A scene file's `translation` or `rotation` word, one of `words` (any case, as the
// options take them); an error at its place when it is none of them.
template <class Mode>
std::optional<Mode> mode_word(const std::optional<ScenePath>& written,
                              const std::vector<std::pair<std::string, Mode>>& words,
                              const char* what, Diagnostics& scene) {
  if (!written) return std::nullopt;
  std::string word = written->path;
  std::transform(word.begin(), word.end(), word.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  std::string names;
  for (const auto& [name, mode] : words) {
    if (name == word) return mode;
    names += (names.empty() ? "" : ", ") + name;
  }
  scene.error(written->where, std::string("expected a ") + what + " mode (" + names + ", as --" +
                                  what + " takes), found " + quote_token(written->path));
  return std::nullopt;
}

// One scene file line's files: its keys (reported in their own file's diagnostics), its
// `pov` include and its `mesh`. False when one has an error.
bool read_scene_object(const SceneObject& line, const AnimationOptions& options,
                       PlannedAnimation& plan, Diagnostics& scene, std::ostream& messages) {
  PlannedObject& object = plan.objects.emplace_back();
  object.name = line.name;
  object.where = line.where;
  object.radius = line.radius.value_or(options.camera.object_radius);
  object.weight = line.weight;
  object.translation = mode_word(line.translation, translation_mode_words(), "translation", scene);
  object.rotation = mode_word(line.rotation, rotation_mode_words(), "rotation", scene);
  bool ok = !(line.translation && !object.translation) && !(line.rotation && !object.rotation);
  const std::string what = " of object " + line.name;
  if (const auto text = read_named(line.keys, options.input_path, "the keyframe file" + what, plan,
                                   scene, read_input)) {
    Diagnostics keys(scene_relative(options.input_path, line.keys.path));
    object.source_name = keys.source_name();
    ok = read_keys(*text, options, keys, object) && ok;
    ok = !report(keys, {options.quiet, options.werror}, messages) && ok;
  } else {
    ok = false;
  }
  if (line.pov) {
    const auto text = read_named(*line.pov, options.input_path, "the pov include" + what, plan,
                                 scene, read_input);
    if (text && !declares_object(*text)) {
      scene.error(line.pov->where, "'" + line.pov->path +
                                       "' declares no KF_Object (expected '#declare KF_Object = "
                                       "...'), which the frames place as object " +
                                       line.name);
    }
    ok = text && declares_object(*text) && ok;
    if (text) {
      object.pov_text = *text;
      object.pov_path = scene_relative(options.input_path, line.pov->path);
      object.pov_include = include_file_name(line.pov->path, "pov include");
    }
  }
  if (line.mesh) {
    const auto mesh =
        read_named(*line.mesh, options.input_path, "the mesh" + what, plan, scene, read_gltf_mesh);
    if (mesh) object.mesh = std::make_shared<const GltfMesh>(std::move(*mesh));
    ok = mesh.has_value() && ok;
  }
  return ok;
}

// Two `pov` includes of one file name would be one file beside the frames.
void check_include_names(const SceneFile& file, const PlannedAnimation& plan,
                         const AnimationOptions& options, Diagnostics& scene) {
  const std::string template_name = std::filesystem::path(options.template_path).filename();
  for (std::size_t i = 0; i < file.objects.size() && i < plan.objects.size(); ++i) {
    const PlannedObject& object = plan.objects[i];
    if (object.pov_include.empty()) continue;
    const std::string path = scene_relative(options.input_path, file.objects[i].pov->path);
    const auto clash = [&](std::size_t j) {
      const SceneObject& other = file.objects[j];
      return plan.objects[j].pov_include == object.pov_include &&
             scene_relative(options.input_path, other.pov->path) != path;
    };
    std::size_t j = 0;
    while (j < i && !clash(j)) ++j;
    if (j < i || object.pov_include == template_name) {
      scene.error(file.objects[i].pov->where,
                  "'" + object.pov_include + "' is also the file name of " +
                      (j < i ? "object " + file.objects[j].name + "'s pov include"
                             : std::string("the template")) +
                      ", and the frames include both from their own folder: rename one");
    }
  }
}

// The warning, once an object, that it holds its first or last pose for part of the clip.
void warn_about_held(const SceneFile& file, const PlannedAnimation& plan, Diagnostics& scene) {
  const auto [start, end] = clip_span(plan);
  for (std::size_t i = 0; i < plan.objects.size(); ++i) {
    const Track& track = *plan.objects[i].track;
    std::string held;
    if (track.start_time() > start) {
      held = "its first key's pose from the clip's start, t = " + format_number(start) +
             " s, to its first key at " + format_number(track.start_time()) + " s";
    }
    if (track.end_time() < end) {
      held += (held.empty() ? "its last key's pose from " : ", and its last key's pose from ") +
              format_number(track.end_time()) + " s to the clip's end at " + format_number(end) +
              " s";
    }
    if (!held.empty()) {
      scene.warning(file.objects[i].where, "object " + file.objects[i].name + " holds " + held +
                                               " (the clip runs from the earliest first key to "
                                               "the latest last)");
    }
  }
}

bool load_scene_file(const std::string& text, const AnimationOptions& options,
                     PlannedAnimation& plan, std::ostream& messages) {
  plan.scene.named_objects = true;
  Diagnostics scene(plan.source_name);
  // The lines without errors are read on, so that every file they name is checked too:
  // a missing key file is reported with a mistyped word on another line, not after it.
  const SceneFile file = parse_scene_file(text, scene);
  bool ok = !scene.has_errors();
  for (const SceneObject& line : file.objects) {
    ok = read_scene_object(line, options, plan, scene, messages) && ok;
  }
  check_include_names(file, plan, options, scene);
  if (ok && !scene.has_errors()) warn_about_held(file, plan, scene);
  return !report(scene, {options.quiet, options.werror}, messages) && ok;
}

}  // namespace

std::pair<double, double> clip_span(const PlannedAnimation& plan) {
  double start = plan.objects.front().track->start_time();
  double end = plan.objects.front().track->end_time();
  for (const PlannedObject& object : plan.objects) {
    start = std::min(start, object.track->start_time());
    end = std::max(end, object.track->end_time());
  }
  return {start, end};
}

bool declares_object(const std::string& text) {
  static const std::regex declaration(R"(#[ \t]*declare[ \t]+KF_Object\b)");
  return std::regex_search(text, declaration);
}

bool load_objects(const AnimationOptions& options, PlannedAnimation& plan, std::ostream& messages) {
  const bool from_stdin = options.input_path == "-";
  plan.source_name = from_stdin ? "<stdin>" : options.input_path;
  plan.inputs.push_back({options.input_path, "the keyframe file"});
  std::string text;
  try {
    text = read_input(options.input_path);
  } catch (const std::runtime_error& e) {
    throw RunError(e.what());
  }
  if (is_scene_file(text)) {
    plan.inputs.back().what = "the scene file";
    return load_scene_file(text, options, plan, messages);
  }
  PlannedObject& object = plan.objects.emplace_back();
  object.name = "object";
  object.source_name = plan.source_name;
  object.radius = options.camera.object_radius;
  Diagnostics diagnostics(plan.source_name);
  const bool ok = read_keys(text, options, diagnostics, object);
  return !report(diagnostics, {options.quiet, options.werror}, messages) && ok;
}

}  // namespace keyframe::internal
