// The viewer's animation: poses and views at any time, and what is drawn beside them.
#include "keyframe/view/viewed_animation.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <utility>

#include "keyframe/output/trail_writer.hpp"

namespace keyframe::view {

namespace {

constexpr std::size_t kCameraPathPoints = 4096;

}  // namespace

ViewedAnimation::Object::Object(const PlannedObject& planned, ObjectShape object_shape,
                                const FrameTiming& timing)
    : shape(std::move(object_shape)), sampler(*planned.interpolator) {
  const Track& track = *planned.track;
  for (std::size_t i = 0; i < track.size(); ++i) key_positions.push_back(track.position(i));
  trail_times = keyframe::trail_times(key_passing_times(*planned.interpolator), timing);
  for (double t : trail_times) trail_points.push_back(sampler.position(t));
}

ViewedAnimation::ViewedAnimation(std::unique_ptr<const PlannedAnimation> plan,
                                 std::vector<ObjectShape> shapes)
    : plan_(std::move(plan)),
      positions_(*plan_->target),
      replay_positions_(*plan_->target),
      planner_(*plan_->camera) {
  if (shapes.size() != plan_->objects.size()) {
    throw std::logic_error("ViewedAnimation: a shape for each of the plan's objects");
  }
  objects_.reserve(shapes.size());
  for (std::size_t i = 0; i < shapes.size(); ++i) {
    objects_.emplace_back(plan_->objects[i], std::move(shapes[i]), plan_->timing);
    const std::vector<double>& times = track(i).times();
    key_count_ += times.size();
    key_times_.insert(key_times_.end(), times.begin(), times.end());
  }
  std::sort(key_times_.begin(), key_times_.end());
  key_times_.erase(std::unique(key_times_.begin(), key_times_.end()), key_times_.end());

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

std::vector<Pose> ViewedAnimation::poses(double t) {
  std::vector<Pose> poses;
  poses.reserve(objects_.size());
  for (Object& object : objects_) poses.push_back(object.sampler.pose(t));
  return poses;
}

std::size_t ViewedAnimation::segment(std::size_t object, double t) const {
  const std::vector<double>& times = track(object).times();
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

std::vector<std::string> ViewedAnimation::watched_files() const {
  std::vector<std::string> files;
  for (const RunFile& input : plan_->inputs) {
    // Keys from standard input cannot be read again: nothing reloads.
    if (input.path == "-") return {};
    files.push_back(input.path);
  }
  return files;
}

}  // namespace keyframe::view
