// What the viewer shows of a planned animation, at any time and in any order: the
// object's pose and the camera's view as the POV-Ray frames have them, the trail, the
// keys, the camera's own path, the ground's rule, and the object's triangles.
#pragma once

#include <cstddef>
#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "keyframe/camera/camera.hpp"
#include "keyframe/camera/camera_sky.hpp"
#include "keyframe/gltf/glider_mesh.hpp"
#include "keyframe/load/planned_animation.hpp"
#include "keyframe/motion/sampler.hpp"

namespace keyframe::view {

// The template's ground (templates/default.inc), as numbers for the shader: its height
// and squares by the rule of the template's scenery block.
struct GroundRule {
  double y = 0;       // KF_Ground_Y: below the lowest point of the path and the camera
  double finest = 1;  // KF_Finest: the smallest squares' side
};

class ViewedAnimation {
 public:
  // Takes the plan (loaded, checked) and the object's triangles (the glider, or the
  // --gltf-mesh model). Plans every frame's camera once, as the batch run does.
  ViewedAnimation(std::unique_ptr<const PlannedAnimation> plan, std::vector<MeshPart> mesh);
  ViewedAnimation(const ViewedAnimation&) = delete;
  ViewedAnimation& operator=(const ViewedAnimation&) = delete;

  const PlannedAnimation& plan() const { return *plan_; }
  const std::vector<MeshPart>& mesh() const { return mesh_; }
  const FrameTiming& timing() const { return plan_->timing; }
  double start() const { return plan_->timing.start; }
  double end() const { return plan_->timing.time(plan_->timing.count - 1); }
  std::size_t key_count() const { return track().size(); }

  Pose pose(double t) { return sampler_.pose(t); }
  MotionRates rates(double t) { return sampler_.rates(t); }
  // Every object's position at t, as the camera planner takes them.
  const std::vector<Vec3>& positions(double t) { return positions_.positions(t); }

  // The camera at t exactly as keyframe writes it: frame i's view at frame i's time;
  // between frames i and i + 1, the view the planner gives after frame i (as it does
  // for a motion-blur sub-frame), whatever was asked before.
  CameraView camera(double t);

  // The key segment holding t: i with t_i <= t < t_{i+1} (the last segment at the end).
  std::size_t segment(double t) const;
  double key_time(std::size_t i) const { return track().time(i); }
  // The keys' places, in order.
  const std::vector<Vec3>& key_positions() const { return key_positions_; }

  // The trail as --trail writes it (trail_times(): every frame, or evenly spaced, and
  // every key time), and the times of its points.
  const std::vector<Vec3>& trail_points() const { return trail_points_; }
  const std::vector<double>& trail_times() const { return trail_times_; }
  // The camera's location at most 4096 frames evenly spaced, first and last included.
  const std::vector<Vec3>& camera_path() const { return camera_path_; }

  GroundRule ground() const;

 private:
  const Track& track() const { return *plan_->objects.front().track; }

  // The planner's sky state after every kCheckpointStride-th frame: a view between
  // frames is found by replaying at most that many frames from the checkpoint before.
  static constexpr std::uint64_t kCheckpointStride = 16;

  std::unique_ptr<const PlannedAnimation> plan_;
  std::vector<MeshPart> mesh_;
  Sampler sampler_;
  TargetSampler positions_, replay_positions_;
  CameraPlanner planner_;               // a copy of the plan's, asked out of order
  std::vector<SkyKeeper> checkpoints_;  // state after frame k * stride
  std::vector<CameraView> checkpoint_views_;
  std::vector<Vec3> key_positions_;
  std::vector<Vec3> trail_points_;
  std::vector<double> trail_times_;
  std::vector<Vec3> camera_path_;
};

}  // namespace keyframe::view
