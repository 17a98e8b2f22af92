#include "keyframe/animation.hpp"

#include <filesystem>
#include <ostream>
#include <regex>
#include <sstream>
#include <stdexcept>
#include <tuple>
#include <utility>

#include "keyframe/frame_manifest.hpp"
#include "keyframe/gltf_animation.hpp"
#include "keyframe/gltf_writer.hpp"
#include "keyframe/output_files.hpp"
#include "keyframe/pose_table.hpp"
#include "keyframe/progress.hpp"
#include "keyframe/raw_keyframes.hpp"
#include "keyframe/report.hpp"
#include "keyframe/sampler.hpp"
#include "keyframe/scene_writer.hpp"
#include "keyframe/timing_warnings.hpp"
#include "keyframe/trail_writer.hpp"

namespace keyframe {

namespace {

// A failure that is reported as "keyframe: error: ..." (not tied to a line).
struct RunError : std::runtime_error {
  using std::runtime_error::runtime_error;
};
// The same for a bad option value: exit status 2.
struct UsageError : RunError {
  using RunError::RunError;
};

// --ease SPEC: a CSS timing, or table:FILE, read and checked like the keyframes.
std::optional<Ease> resolve_ease(const std::string& spec, std::ostream& messages) {
  const std::string table_prefix = "table:";
  if (spec.compare(0, table_prefix.size(), table_prefix) == 0) {
    const std::string path = spec.substr(table_prefix.size());
    std::string text;
    try {
      text = read_input(path);
    } catch (const std::runtime_error& e) {
      throw RunError(std::string("--ease table: ") + e.what());
    }
    Diagnostics diagnostics(path);
    std::optional<Ease> ease = parse_ease_table(text, diagnostics);
    for (const Diagnostic& d : diagnostics.items()) messages << diagnostics.format(d) << '\n';
    return ease;
  }
  std::string error;
  std::optional<Ease> ease = parse_ease_spec(spec, error);
  if (!ease) throw UsageError("--ease: " + error);
  return ease;
}

std::string read_template(const std::string& path) {
  std::string text;
  try {
    text = read_input(path);
  } catch (const std::runtime_error& e) {
    throw RunError(std::string("template: ") + e.what());
  }
  // Without it every frame would fail in POV-Ray, one by one, long after this run.
  static const std::regex declares_object(R"(#[ \t]*declare[ \t]+KF_Object\b)");
  if (!std::regex_search(text, declares_object)) {
    throw RunError("template '" + path +
                   "' declares no KF_Object (expected '#declare KF_Object = ...')");
  }
  return text;
}

// `what`: "template" or "trail", for the message.
std::string include_file_name(const std::string& path, const char* what) {
  const std::string name = std::filesystem::path(path).filename().string();
  // It is written inside a POV-Ray string literal, which has no escape for these.
  if (name.find_first_of("\"\\") != std::string::npos) {
    throw RunError(std::string(what) + " file name '" + name + "' must not contain '\"' or '\\'");
  }
  return name;
}

// --camera path:FILE: read, parsed and checked like the keyframes, and against the
// object's path (no key inside the object).
std::optional<CameraPath> load_camera_path(const AnimationOptions& options,
                                           const Interpolator& object, std::ostream& messages) {
  std::string text;
  try {
    text = read_input(options.camera_path);
  } catch (const std::runtime_error& e) {
    throw RunError(std::string("--camera path: ") + e.what());
  }
  Diagnostics diagnostics(options.camera_path);
  const RawKeyframes raw = parse_camera_keys(text, diagnostics);
  // Validating what failed to parse would only add confusing follow-on errors.
  std::optional<CameraPath> path =
      diagnostics.has_errors()
          ? std::nullopt
          : build_camera_path(raw, options.interpolation.translation, diagnostics);
  if (path) check_camera_keys_clear(raw, *path, object, options.camera.object_radius, diagnostics);
  if (report(diagnostics, {options.quiet, options.werror}, messages)) return std::nullopt;
  return path;
}

// --poses, --keys and --gltf: an output written over a file the run reads or writes
// would destroy it silently, so such a path is a usage error.
void check_output_paths(const AnimationOptions& options, const std::string& template_copy_path) {
  const std::string ease_table =
      options.ease_spec.compare(0, 6, "table:") == 0 ? options.ease_spec.substr(6) : "";
  const std::string gltf_buffer =
      gltf_format(options.gltf_path) == GltfFormat::text ? gltf_buffer_path(options.gltf_path) : "";
  const std::vector<RunFile> outputs{{options.poses_path, "the --poses table"},
                                     {options.keys_path, "the --keys table"},
                                     {options.gltf_path, "the --gltf asset"},
                                     {gltf_buffer, "the --gltf asset's buffer"}};
  const char* const names[] = {"--poses", "--keys", "--gltf", "--gltf"};
  const bool frames = !options.output_prefix.empty();
  for (std::size_t i = 0; i < outputs.size(); ++i) {
    if (outputs[i].path.empty()) continue;
    std::vector<RunFile> others{
        {options.input_path, "the keyframe file"},
        {options.camera_path, "the camera path file"},
        {ease_table, "the --ease table"},
        {options.gltf_mesh_path, "the --gltf-mesh model"},
    };
    if (frames) {
      others.push_back({options.template_path, "the template"});
      others.push_back({template_copy_path, "the template's copy beside the frames"});
      others.push_back({trail_path(options.output_prefix), "the trail include (--trail)"});
    }
    for (std::size_t j = 0; j < outputs.size(); ++j) {
      if (j != i) others.push_back(outputs[j]);
    }
    const std::string clash = table_path_clash(outputs[i].path, options.output_prefix, others);
    if (!clash.empty()) throw UsageError(std::string(names[i]) + ": " + clash);
  }
}

int run(const AnimationOptions& options, std::ostream& messages) {
  InterpolationOptions interpolation = options.interpolation;
  const std::optional<Ease> ease = resolve_ease(options.ease_spec, messages);
  if (!ease) return kExitInputError;
  interpolation.ease = *ease;

  const bool from_stdin = options.input_path == "-";
  Diagnostics diagnostics(from_stdin ? "<stdin>" : options.input_path);
  std::string text;
  try {
    text = read_input(options.input_path);
  } catch (const std::runtime_error& e) {
    throw RunError(e.what());
  }
  const RawKeyframes raw = parse_keyframes(text, diagnostics);
  std::optional<Track> track;
  // Validating what failed to parse would only add confusing follow-on errors.
  if (!diagnostics.has_errors()) track = build_track(raw, options.track, diagnostics);
  if (track) {
    warn_about_close_keys(raw, *track, options.fps, diagnostics);
    warn_about_last_key(raw, *track, options.fps, diagnostics);
  }
  if (report(diagnostics, {options.quiet, options.werror}, messages) || !track)
    return kExitInputError;

  const std::string template_text = read_template(options.template_path);
  const std::string include_name = include_file_name(options.template_path, "template");
  const std::string trail_name =
      options.trail ? include_file_name(trail_path(options.output_prefix), "trail") : std::string();

  const auto timing =
      frame_timing(track->start_time(), track->end_time(), options.fps, options.max_frames);
  if (!timing) {
    throw RunError(
        "the animation would have " +
        format_number(unlimited_frame_count(track->start_time(), track->end_time(), options.fps)) +
        " frames (" + format_number(track->end_time() - track->start_time()) + " s at " +
        format_number(options.fps) + " fps), more than the limit of " +
        std::to_string(options.max_frames) + "; raise it with --max-frames if that is meant");
  }

  const Interpolator interpolator(*track, interpolation);
  const std::optional<CameraPath> keyed_camera =
      options.camera.mode == CameraMode::path ? load_camera_path(options, interpolator, messages)
                                              : std::nullopt;
  if (options.camera.mode == CameraMode::path && !keyed_camera) return kExitInputError;
  SceneSettings scene;
  scene.template_include = include_name;
  scene.trail_include = trail_name;
  scene.aspect = options.camera.aspect();
  scene.object_radius = options.camera.object_radius;
  scene.frame_count = timing->count;
  scene.blur = options.blur;
  scene.path = sample_path_bounds(interpolator, *timing);
  const auto plan_camera = [&] {
    try {
      return CameraPlanner(interpolator, *timing, options.camera, scene.path,
                           keyed_camera ? &*keyed_camera : nullptr, options.blur);
    } catch (const CameraError& e) {
      if (options.camera.mode != CameraMode::path) throw RunError(e.what());
      throw RunError("--camera path:" + options.camera_path + ": " + e.what());
    }
  };
  CameraPlanner camera = plan_camera();
  scene.camera_min = camera.location_min();
  scene.camera_max = camera.location_max();
  // The sub-frames walk the clip with a sampler and a camera of their own, each in
  // increasing time as both expect (the sky carries over from view to view), so the
  // frames' own views are those of a run without blur, byte for byte.
  CameraPlanner subframe_camera = camera;

  const std::string template_copy_path =
      (std::filesystem::path(prefix_directory(options.output_prefix)) / include_name).string();
  if (!options.gltf_path.empty() && !gltf_format(options.gltf_path)) {
    throw UsageError("--gltf: '" + options.gltf_path +
                     "' must end in .glb (one binary file) or .gltf (JSON and a .bin)");
  }
  check_output_paths(options, template_copy_path);

  if (options.check) {
    // What --gltf could refuse before writing: frames too close for its floats, and
    // --gltf-mesh.
    if (!options.gltf_path.empty()) {
      GltfRecorder(interpolator, *timing, options.camera.aspect(), options.camera.object_radius);
      if (!options.gltf_mesh_path.empty()) check_gltf_mesh(options.gltf_mesh_path);
    }
    messages << "keyframe: " << diagnostics.source_name() << ": " << track->size()
             << (track->size() == 1 ? " key, " : " keys, ") << timing->count
             << (timing->count == 1 ? " frame" : " frames") << " at " << format_number(options.fps)
             << " fps";
    if (options.blur.enabled()) {
      messages << ", " << options.blur.subframes << " sub-frames each (--motion-blur)";
    }
    messages << "; nothing written (--check)\n";
    return kExitSuccess;
  }

  // Everything is known to be good: only now is anything written. What the run makes
  // is noted as it goes, and removed should it fail part-way (a full disk, an internal
  // error): a failed run leaves no file of its own behind, and what it had replaced (its
  // frames, and a table or the asset already put in place) holds this run's own, whole.
  // The summary is printed once everything is written.
  CreatedPaths created;
  std::optional<FrameWriter> frames;
  std::ostringstream summary;
  const auto write_outputs = [&] {
    // The tables and the glTF asset are opened first, so that a path that cannot be
    // written (or a --gltf-mesh that cannot be read) stops the run before anything else
    // is; they replace the old ones only after every frame is whole.
    const auto staged_directory = [&](const std::string& path) {
      if (path != "-") created.create_directories(prefix_directory(path));
    };
    std::optional<StagedFile> poses, keys;
    if (!options.poses_path.empty()) {
      staged_directory(options.poses_path);
      poses.emplace(options.poses_path);
      poses->append(pose_table_header());
    }
    if (!options.keys_path.empty()) {
      staged_directory(options.keys_path);
      keys.emplace(options.keys_path);
      keys->append(key_table(*track, *timing));
    }
    std::optional<GltfRecorder> gltf_channels;
    std::optional<GltfFile> gltf;
    if (!options.gltf_path.empty()) {
      gltf_channels.emplace(interpolator, *timing, options.camera.aspect(),
                            options.camera.object_radius, options.gltf_bake);
      staged_directory(options.gltf_path);
      gltf.emplace(options.gltf_path, *gltf_format(options.gltf_path), options.gltf_mesh_path,
                   options.camera.object_radius);
    }
    const bool write_frames = !options.output_prefix.empty();
    const int digits = frame_number_digits(timing->count);
    if (write_frames) {
      created.create_directories(prefix_directory(options.output_prefix));
      std::error_code same_error;
      if (!std::filesystem::equivalent(options.template_path, template_copy_path, same_error)) {
        created.note_if_new(template_copy_path);
        write_file_if_changed(template_copy_path, template_text);
      }
      if (options.trail) {
        created.note_if_new(trail_path(options.output_prefix));
        write_trail(options.output_prefix, interpolator, *timing);
      }
      frames.emplace(options.output_prefix, timing->count, digits, options.blur.subframes);
    }

    Sampler sampler(interpolator), subframe_sampler(interpolator);
    std::string buffer;
    std::uint64_t written = 0, subframes_written = 0;
    const bool blur = frames && options.blur.enabled();
    std::string row;
    std::optional<Progress> progress;
    progress.emplace(options.progress, timing->count, messages);
    for (std::uint64_t i = 0; i < timing->count; ++i) {
      FrameState frame;
      frame.index = i;
      frame.time = timing->time(i);
      frame.pose = sampler.pose(frame.time);
      frame.camera = camera.view(frame.time, frame.pose.position);
      if (frames) {
        write_scene(buffer, scene, frame);
        if (frames->write(i, buffer) == WriteResult::written) ++written;
      }
      for (int k = 0; blur && k < options.blur.subframes; ++k) {
        FrameState sub;
        sub.index = i;
        sub.subframe = k;
        sub.time = subframe_time(*timing, i, options.blur, k);
        sub.pose = subframe_sampler.pose(sub.time);
        sub.camera = subframe_camera.view(sub.time, sub.pose.position);
        write_scene(buffer, scene, sub);
        if (frames->write_subframe(i, k, buffer) == WriteResult::written) ++subframes_written;
      }
      if (poses) {
        row.clear();
        append_pose_row(row, frame, sampler.rates(frame.time));
        poses->append(row);
      }
      if (gltf_channels) gltf_channels->add_frame(frame);
      progress->frame_done(i + 1);
    }
    progress.reset();  // erase the line before the summary
    // What is put in place only now, every frame being whole: the asset first (the
    // likeliest to fail: it is written whole here), then the tables, and last the stale
    // frames removed, so that a failure on the way keeps an earlier run's files.
    std::string gltf_line;
    if (gltf) {
      GltfAnimation animation = gltf_channels->finish();
      gltf_channels.reset();
      const std::string channels = animation.describe();
      created.note_if_new(options.gltf_path);
      if (gltf_format(options.gltf_path) == GltfFormat::text) {
        created.note_if_new(gltf_buffer_path(options.gltf_path));
      }
      const WriteResult result = gltf->write(std::move(animation));
      gltf_line = "keyframe: glTF " + options.gltf_path + ": " + channels + " (" +
                  (result == WriteResult::written ? "written" : "unchanged") + ")\n";
    }
    for (const auto& [table, path] : {std::pair{&poses, &options.poses_path},
                                      std::pair{&keys, &options.keys_path}}) {
      if (!*table) continue;
      if (*path != "-") created.note_if_new(*path);
      (*table)->commit();
    }
    if (write_frames) {
      // Only after every frame is in place: an interrupted run removes nothing.
      const std::size_t removed =
          remove_stale_frames(options.output_prefix, timing->count, digits, options.blur.subframes);
      if (!options.trail) remove_stale_trail(options.output_prefix);
      // Last: the tools trust it to describe frames that are all in place.
      std::vector<std::string> includes{include_name};
      if (options.trail) includes.push_back(trail_name);
      const std::string manifest = frame_manifest_path(options.output_prefix);
      created.note_if_new(manifest);
      write_file_if_changed(
          manifest, frame_manifest_text({options.output_prefix, timing->count, digits,
                                         options.blur.subframes, options.blur.shutter, options.fps,
                                         timing->start, options.camera.width,
                                         options.camera.height, includes}));
      summary << "keyframe: " << timing->count << (timing->count == 1 ? " frame, " : " frames, ")
              << format_number(track->end_time() - track->start_time()) << " s at "
              << format_number(options.fps)
              << " fps: " << frame_path(options.output_prefix, 0, digits);
      if (timing->count > 1) {
        summary << " .. " << frame_path(options.output_prefix, timing->count - 1, digits);
      }
      summary << " (" << written << " written, " << timing->count - written << " unchanged";
      if (removed > 0) summary << ", " << removed << " stale frame files removed";
      summary << ")\n";
      if (blur) {
        const std::uint64_t subframes =
            timing->count * static_cast<std::uint64_t>(options.blur.subframes);
        summary << "keyframe: motion blur: " << options.blur.subframes
                << " sub-frames a frame, shutter " << format_number(options.blur.shutter) << " ("
                << format_number(options.blur.shutter * 360)
                << " degrees): " << subframe_path(options.output_prefix, 0, digits, 0) << " .. "
                << subframe_path(options.output_prefix, timing->count - 1, digits,
                                 options.blur.subframes - 1)
                << " (" << subframes_written << " written, " << subframes - subframes_written
                << " unchanged)\n";
      }
    }
    summary << gltf_line;
  };
  try {
    write_outputs();
  } catch (...) {
    // The tables' and the asset's temporaries went with them; the run's own frames and
    // files go now.
    if (frames) frames->remove_created();
    created.remove();
    throw;
  }
  messages << summary.str();
  return kExitSuccess;
}

}  // namespace

int run_animation(const AnimationOptions& options, std::ostream& messages) {
  try {
    return run(options, messages);
  } catch (const UsageError& e) {
    messages << "keyframe: error: " << e.what() << '\n';
    return kExitUsageError;
  } catch (const std::runtime_error& e) {
    messages << "keyframe: error: " << e.what() << '\n';
    return kExitInputError;
  } catch (const std::logic_error& e) {
    // A broken invariant (a non-finite number reaching a scene, say): say so plainly
    // rather than abort. The frames already renamed into place are whole.
    messages << "keyframe: " << e.what() << "; this is a bug in keyframe, please report it\n";
    return kExitInternalError;
  }
}

}  // namespace keyframe
