// The runner: load and plan, check the outputs, then write them frame by frame. It
// only runs the stages; each is in its own files.
#include "keyframe/run/run_animation.hpp"

#include <filesystem>
#include <optional>
#include <ostream>
#include <string>

#include "keyframe/base/file_paths.hpp"
#include "keyframe/base/number_format.hpp"
#include "keyframe/gltf/gltf_animation.hpp"
#include "keyframe/gltf/gltf_writer.hpp"
#include "keyframe/load/planned_animation.hpp"
#include "keyframe/load/run_error.hpp"
#include "keyframe/output/frame_files.hpp"
#include "keyframe/output/trail_writer.hpp"
#include "keyframe/run/output_paths.hpp"
#include "keyframe/run/progress.hpp"
#include "run_outputs.hpp"

namespace keyframe {

namespace {

// --check: what --gltf could refuse before writing (frames too close for its floats;
// load checked --gltf-mesh), then one line about the animation.
int check_only(const AnimationOptions& options, const PlannedAnimation& plan,
               std::ostream& messages) {
  if (!options.gltf_path.empty()) {
    GltfRecorder(*plan.interpolator, plan.timing, options.camera.aspect(),
                 options.camera.object_radius);
  }
  const std::size_t keys = plan.track->size();
  const std::uint64_t frames = plan.timing.count;
  messages << "keyframe: " << plan.source_name << ": " << keys << (keys == 1 ? " key, " : " keys, ")
           << frames << (frames == 1 ? " frame" : " frames") << " at " << format_number(options.fps)
           << " fps";
  if (options.blur.enabled()) {
    messages << ", " << options.blur.subframes << " sub-frames each (--motion-blur)";
  }
  messages << "; nothing written (--check)\n";
  return kExitSuccess;
}

// Every frame, and every sub-frame, to every output. The sub-frames walk the clip with
// a sampler and a camera of their own, each in increasing time as both expect (the sky
// carries over from view to view), so the frames' own views are those of a run without
// blur, byte for byte.
void write_frames(const AnimationOptions& options, const PlannedAnimation& plan,
                  RunOutputs& outputs, std::ostream& messages) {
  CameraPlanner camera = *plan.camera, subframe_camera = *plan.camera;
  Sampler sampler(*plan.interpolator), subframe_sampler(*plan.interpolator);
  std::optional<Progress> progress;
  progress.emplace(options.progress, plan.timing.count, messages);
  for (std::uint64_t i = 0; i < plan.timing.count; ++i) {
    FrameState frame;
    frame.index = i;
    frame.time = plan.timing.time(i);
    frame.pose = sampler.pose(frame.time);
    frame.camera = camera.view(frame.time, {frame.pose.position});
    outputs.write_frame(frame, outputs.wants_rates() ? sampler.rates(frame.time) : MotionRates{});
    for (int k = 0; outputs.blurs() && k < options.blur.subframes; ++k) {
      FrameState sub;
      sub.index = i;
      sub.subframe = k;
      sub.time = subframe_time(plan.timing, i, options.blur, k);
      sub.pose = subframe_sampler.pose(sub.time);
      sub.camera = subframe_camera.view(sub.time, {sub.pose.position});
      outputs.write_subframe(sub);
    }
    progress->frame_done(i + 1);
  }
  progress.reset();  // erase the line before the summary
}

int run(const AnimationOptions& options, std::ostream& messages) {
  const std::unique_ptr<const PlannedAnimation> plan = load_animation(options, messages);
  if (!plan) return kExitInputError;
  SceneSettings scene = plan->scene;
  if (options.trail)
    scene.trail_include = include_file_name(trail_path(options.output_prefix), "trail");

  if (!options.gltf_path.empty() && !gltf_format(options.gltf_path)) {
    throw UsageError("--gltf: '" + options.gltf_path +
                     "' must end in .glb (one binary file) or .gltf (JSON and a .bin)");
  }
  const std::string template_copy_path =
      (std::filesystem::path(prefix_directory(options.output_prefix)) / scene.template_include)
          .string();
  check_output_paths(options, *plan, template_copy_path);
  if (options.check) return check_only(options, *plan, messages);

  // Everything is known to be good: only now is anything written. The summary is
  // printed once everything is.
  RunOutputs outputs(options, *plan, scene);
  std::string summary;
  try {
    outputs.open();
    write_frames(options, *plan, outputs, messages);
    summary = outputs.finish();
  } catch (...) {
    outputs.remove_created();
    throw;
  }
  messages << summary;
  return kExitSuccess;
}

}  // namespace

int run_animation(const AnimationOptions& options, std::ostream& messages) {
  try {
    return run(options, messages);
  } catch (...) {
    return report_error(messages);
  }
}

}  // namespace keyframe
