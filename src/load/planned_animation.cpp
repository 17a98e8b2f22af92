// Load: text to a planned animation. The order of the checks is the order of the
// messages a user sees: the --ease spec, the keyframes, the template, the frame count,
// the camera path, the --gltf-mesh model, the camera plan.
#include "keyframe/load/planned_animation.hpp"

#include <filesystem>
#include <ostream>
#include <regex>
#include <string>
#include <utility>

#include "keyframe/base/input_file.hpp"
#include "keyframe/base/number_format.hpp"
#include "keyframe/base/report.hpp"
#include "keyframe/input/camera_keys.hpp"
#include "keyframe/input/ease_spec.hpp"
#include "keyframe/input/ease_table.hpp"
#include "keyframe/input/gltf_mesh.hpp"
#include "keyframe/input/raw_keyframes.hpp"
#include "keyframe/motion/easing.hpp"
#include "keyframe/motion/timing_warnings.hpp"

namespace keyframe {

namespace {

// An input file read by `read` (read_input, read_gltf_mesh), noted first in the plan's
// list of inputs as `what`; RunError, `option` before the reader's message, when it
// cannot be read.
template <class Read>
auto read_listed(const std::string& path, const char* what, const std::string& option,
                 PlannedAnimation& plan, Read read) {
  plan.inputs.push_back({path, what});
  try {
    return read(path);
  } catch (const std::runtime_error& e) {
    throw RunError(option + e.what());
  }
}

// --ease SPEC: a CSS timing, or table:FILE, read and checked like the keyframes.
std::optional<Ease> resolve_ease(const std::string& spec, PlannedAnimation& plan,
                                 std::ostream& messages) {
  if (const std::optional<std::string> path = ease_table_path(spec)) {
    const std::string text =
        read_listed(*path, "the --ease table", "--ease table: ", plan, read_input);
    Diagnostics diagnostics(*path);
    std::optional<EaseTable> table = parse_ease_table(text, diagnostics);
    for (const Diagnostic& d : diagnostics.items()) messages << diagnostics.format(d) << '\n';
    if (!table) return std::nullopt;
    return make_ease(std::move(*table));
  }
  std::string error;
  const std::optional<EaseSpec> ease = parse_ease_spec(spec, error);
  if (!ease) throw UsageError("--ease: " + error);
  return make_ease(*ease);
}

std::string read_template(const std::string& path, PlannedAnimation& plan) {
  std::string text = read_listed(path, "the template", "template: ", plan, read_input);
  // Without it every frame would fail in POV-Ray, one by one, long after this run.
  static const std::regex declares_object(R"(#[ \t]*declare[ \t]+KF_Object\b)");
  if (!std::regex_search(text, declares_object)) {
    throw RunError("template '" + path +
                   "' declares no KF_Object (expected '#declare KF_Object = ...')");
  }
  return text;
}

// The template's scenery block, which the viewer draws with, checked in every run: a
// block the viewer cannot read is an error in the batch run too, so that the window
// and the frames never disagree about one template. False after reporting its errors.
bool load_scenery(const AnimationOptions& options, PlannedAnimation& plan, std::ostream& messages) {
  Diagnostics diagnostics(options.template_path);
  const std::optional<Scenery> scenery = read_scenery(plan.template_text, diagnostics);
  if (scenery) plan.scenery = *scenery;
  return !report(diagnostics, {options.quiet, options.werror}, messages) && scenery;
}

// --camera path:FILE: read, parsed and checked like the keyframes, and against the
// object's path (no key inside the object). False after reporting its errors.
bool load_camera_path(const AnimationOptions& options, PlannedAnimation& plan,
                      std::ostream& messages) {
  const std::string text =
      read_listed(options.camera_path, "the camera path file", "--camera path: ", plan, read_input);
  Diagnostics diagnostics(options.camera_path);
  const RawKeyframes raw = parse_camera_keys(text, diagnostics);
  // Validating what failed to parse would only add confusing follow-on errors.
  if (!diagnostics.has_errors()) {
    std::optional<CameraPath> path =
        build_camera_path(raw, options.interpolation.translation, diagnostics);
    if (path) plan.keyed_camera.emplace(std::move(*path));
  }
  if (plan.keyed_camera) {
    check_camera_keys_clear(raw, *plan.keyed_camera, *plan.target, diagnostics);
  }
  return !report(diagnostics, {options.quiet, options.werror}, messages) && plan.keyed_camera;
}

// The keyframe file, parsed and validated, with its timing warnings. False after
// reporting its errors.
bool load_track(const AnimationOptions& options, PlannedAnimation& plan, std::ostream& messages) {
  const bool from_stdin = options.input_path == "-";
  Diagnostics diagnostics(from_stdin ? "<stdin>" : options.input_path);
  plan.source_name = diagnostics.source_name();
  const std::string text =
      read_listed(options.input_path, "the keyframe file", "", plan, read_input);
  const RawKeyframes raw = parse_keyframes(text, diagnostics);
  // Validating what failed to parse would only add confusing follow-on errors.
  if (!diagnostics.has_errors()) plan.track = build_track(raw, options.track, diagnostics);
  if (plan.track) {
    warn_about_close_keys(raw, *plan.track, options.fps, diagnostics);
    warn_about_last_key(raw, *plan.track, options.fps, diagnostics);
  }
  return !report(diagnostics, {options.quiet, options.werror}, messages) && plan.track;
}

FrameTiming checked_timing(const AnimationOptions& options, const Track& track) {
  const auto timing =
      frame_timing(track.start_time(), track.end_time(), options.fps, options.max_frames);
  if (!timing) {
    throw RunError(
        "the animation would have " +
        format_number(unlimited_frame_count(track.start_time(), track.end_time(), options.fps)) +
        " frames (" + format_number(track.end_time() - track.start_time()) + " s at " +
        format_number(options.fps) + " fps), more than the limit of " +
        std::to_string(options.max_frames) + "; raise it with --max-frames if that is meant");
  }
  return *timing;
}

}  // namespace

PlannedAnimation::PlannedAnimation() = default;
PlannedAnimation::~PlannedAnimation() = default;

std::string include_file_name(const std::string& path, const char* what) {
  const std::string name = std::filesystem::path(path).filename().string();
  // It is written inside a POV-Ray string literal, which has no escape for these.
  if (name.find_first_of("\"\\") != std::string::npos) {
    throw RunError(std::string(what) + " file name '" + name + "' must not contain '\"' or '\\'");
  }
  return name;
}

std::unique_ptr<const PlannedAnimation> load_animation(const AnimationOptions& options,
                                                       std::ostream& messages) {
  auto plan = std::make_unique<PlannedAnimation>();
  InterpolationOptions interpolation = options.interpolation;
  const std::optional<Ease> ease = resolve_ease(options.ease_spec, *plan, messages);
  if (!ease) return nullptr;
  interpolation.ease = *ease;
  if (!load_track(options, *plan, messages)) return nullptr;

  plan->template_text = read_template(options.template_path, *plan);
  if (!load_scenery(options, *plan, messages)) return nullptr;
  plan->scene.template_include = include_file_name(options.template_path, "template");
  plan->timing = checked_timing(options, *plan->track);
  plan->interpolator.emplace(*plan->track, interpolation);
  plan->target.emplace(CameraTarget::single(*plan->interpolator, options.camera.object_radius));
  if (options.camera.mode == CameraMode::path && !load_camera_path(options, *plan, messages)) {
    return nullptr;
  }
  if (!options.gltf_mesh_path.empty()) {
    plan->mesh = std::make_unique<const GltfMesh>(read_listed(
        options.gltf_mesh_path, "the --gltf-mesh model", "--gltf-mesh: ", *plan, read_gltf_mesh));
  }

  SceneSettings& scene = plan->scene;
  scene.aspect = options.camera.aspect();
  scene.object_radius = options.camera.object_radius;
  scene.frame_count = plan->timing.count;
  scene.blur = options.blur;
  scene.path = sample_path_bounds(*plan->target, plan->timing);
  try {
    plan->camera.emplace(*plan->target, plan->timing, options.camera, scene.path,
                         plan->keyed_camera ? &*plan->keyed_camera : nullptr, options.blur);
  } catch (const CameraError& e) {
    if (options.camera.mode != CameraMode::path) throw RunError(e.what());
    throw RunError("--camera path:" + options.camera_path + ": " + e.what());
  }
  scene.camera_min = plan->camera->location_min();
  scene.camera_max = plan->camera->location_max();
  return plan;
}

}  // namespace keyframe
