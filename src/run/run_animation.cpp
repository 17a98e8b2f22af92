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

// --check: what --gltf could refuse before writing (frames too close for its floats,
// its models; load checked that they are models), then one line about the animation.
int check_only(const AnimationOptions& options, const PlannedAnimation& plan,
               std::ostream& messages) {
  if (!options.gltf_path.empty()) {
    GltfRecorder(plan.objects, plan.timing, options.camera.aspect());
    check_gltf_models(options.gltf_path, *gltf_format(options.gltf_path), plan.objects);
  }
  std::size_t keys = 0;
  for (const PlannedObject& object : plan.objects) keys += object.track->size();
  const std::uint64_t frames = plan.timing.count;
  const std::size_t objects = plan.objects.size();
  messages << "keyframe: " << plan.source_name << ": ";
  if (plan.scene.named_objects) messages << objects << (objects == 1 ? " object, " : " objects, ");
  messages << keys << (keys == 1 ? " key, " : " keys, ") << frames
           << (frames == 1 ? " frame" : " frames") << " at " << format_number(options.fps)
           << " fps";
  if (options.blur.enabled()) {
    messages << ", " << options.blur.subframes << " sub-frames each (--motion-blur)";
  }
  messages << "; nothing written (--check)\n";
  return kExitSuccess;
}

// Every object's pose at `t`, and the camera's view of them, into `state`.
class StateSampler {
 public:
  StateSampler(const PlannedAnimation& plan, const CameraPlanner& camera) : camera_(camera) {
    for (const PlannedObject& object : plan.objects) samplers_.emplace_back(*object.interpolator);
  }
  void sample(double t, FrameState& state) {
    state.time = t;
    state.poses.resize(samplers_.size());
    positions_.resize(samplers_.size());
    for (std::size_t i = 0; i < samplers_.size(); ++i) {
      state.poses[i] = samplers_[i].pose(t);
      positions_[i] = state.poses[i].position;
    }
    state.camera = camera_.view(t, positions_);
  }
  // An object's speeds at t, for --poses.
  MotionRates rates(std::size_t object, double t) { return samplers_[object].rates(t); }

 private:
  CameraPlanner camera_;
  std::vector<Sampler> samplers_;
  std::vector<Vec3> positions_;
};

// Every frame, and every sub-frame, to every output. The sub-frames walk the clip with
// samplers and a camera of their own, each in increasing time as both expect (the sky
// carries over from view to view), so the frames' own views are those of a run without
// blur, byte for byte.
void write_frames(const AnimationOptions& options, const PlannedAnimation& plan,
                  RunOutputs& outputs, std::ostream& messages) {
  StateSampler frames(plan, *plan.camera), subframes(plan, *plan.camera);
  std::optional<Progress> progress;
  progress.emplace(options.progress, plan.timing.count, messages);
  FrameState frame, sub;
  std::vector<MotionRates> rates(plan.objects.size());
  for (std::uint64_t i = 0; i < plan.timing.count; ++i) {
    frame.index = i;
    frames.sample(plan.timing.time(i), frame);
    for (std::size_t o = 0; outputs.wants_rates() && o < rates.size(); ++o) {
      rates[o] = frames.rates(o, frame.time);
    }
    outputs.write_frame(frame, rates);
    for (int k = 0; outputs.blurs() && k < options.blur.subframes; ++k) {
      sub.index = i;
      sub.subframe = k;
      subframes.sample(subframe_time(plan.timing, i, options.blur, k), sub);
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
