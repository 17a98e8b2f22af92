// The viewer's animation: poses and views at any time, and what is drawn beside them.
#include "keyframe/view/viewed_animation.hpp"

#include <algorithm>
#include <cmath>
#include <utility>

#include "keyframe/output/trail_writer.hpp"

namespace keyframe::view {

namespace {

constexpr std::size_t kCameraPathPoints = 4096;

}  // namespace

ViewedAnimation::ViewedAnimation(std::unique_ptr<const PlannedAnimation> plan,
                                 std::vector<MeshPart> mesh)
    : plan_(std::move(plan)),
      mesh_(std::move(mesh)),
      sampler_(*plan_->objects.front().interpolator),
      positions_(*plan_->target),
      replay_positions_(*plan_->target),
      planner_(*plan_->camera) {
  const Track& track = this->track();
  for (std::size_t i = 0; i < track.size(); ++i) key_positions_.push_back(track.position(i));

  trail_times_ =
      keyframe::trail_times(key_passing_times(*plan_->objects.front().interpolator), plan_->timing);
  for (double t : trail_times_) trail_points_.push_back(sampler_.position(t));

  // Every frame's view in order, as the batch run asks for them: the checkpoints, and
  // the camera's path.
  const FrameTiming& timing = plan_->timing;
  const std::uint64_t count = timing.count;
  const std::uint64_t path_stride =
      std::max<std::uint64_t>(1, (count + kCameraPathPoints - 2) / (kCameraPathPoints - 1));
  for (std::uint64_t i = 0; i < count; ++i) {
    const double t = timing.time(i);
    const CameraView view = planner_.view(t, positions_.positions(t));
    if (i % kCheckpointStride == 0) {
      checkpoints_.push_back(planner_.sky_state());
      checkpoint_views_.push_back(view);
    }
    if (i % path_stride == 0 || i + 1 == count) camera_path_.push_back(view.location);
  }
}

CameraView ViewedAnimation::camera(double t) {
  const FrameTiming& timing = plan_->timing;
  const double clamped = std::clamp(t, start(), end());
  // The frame at or before t, within a rounding error of its time.
  double position = (clamped - timing.start) * timing.fps;
  std::uint64_t frame = static_cast<std::uint64_t>(std::max(0.0, std::floor(position + 1e-9)));
  frame = std::min(frame, timing.count - 1);
  const bool on_frame =
      std::abs(clamped - timing.time(frame)) <= 1e-12 * std::max(1.0, std::abs(clamped));
  const std::uint64_t checkpoint = frame / kCheckpointStride;
  if (on_frame && frame % kCheckpointStride == 0) return checkpoint_views_[checkpoint];
  planner_.restore_sky_state(checkpoints_[checkpoint]);
  for (std::uint64_t i = checkpoint * kCheckpointStride + 1; i <= frame; ++i) {
    const double ti = timing.time(i);
    const CameraView view = planner_.view(ti, replay_positions_.positions(ti));
    if (on_frame && i == frame) return view;
  }
  return planner_.view(clamped, replay_positions_.positions(clamped));
}

std::size_t ViewedAnimation::segment(double t) const {
  const std::vector<double>& times = track().times();
  if (times.size() < 2) return 0;
  const auto after = std::upper_bound(times.begin(), times.end(), t);
  const std::size_t i =
      after == times.begin() ? 0 : static_cast<std::size_t>(after - times.begin()) - 1;
  return std::min(i, times.size() - 2);
}

GroundRule ViewedAnimation::ground() const {
  const SceneSettings& scene = plan_->scene;
  const Scenery& scenery = plan_->scenery;
  const double r = scene.object_radius;
  GroundRule rule;
  rule.y = std::min(scene.path.min.y - scenery.ground_below_path * r,
                    scene.camera_min.y - scenery.ground_below_camera * r);
  rule.finest = std::max(r, scenery.square_steps * scene.path.largest_step);
  return rule;
}

}  // namespace keyframe::view
