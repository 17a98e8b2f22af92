// What the viewer shows of a planned animation, at any time and in any order: every
// object's pose and the camera's view as the POV-Ray frames have them, each object's
// trail and keys, the camera's own path, the ground's rule, and each object's triangles.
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

// What shows one object in the window.
struct ObjectShape {
  std::vector<MeshPart> mesh;  // its `mesh` or --gltf-mesh, the glider, or its sphere
  // An object with a `pov` include and no mesh: the window cannot run its POV-Ray
  // code, so it draws the object's bounding sphere, translucent, and names it.
  bool bounding_sphere = false;
};

class ViewedAnimation {
 public:
  // Takes the plan (loaded, checked) and each object's shape, in the plan's order.
  // Plans every frame's camera once, as the batch run does.
  ViewedAnimation(std::unique_ptr<const PlannedAnimation> plan, std::vector<ObjectShape> shapes);
  ViewedAnimation(const ViewedAnimation&) = delete;
  ViewedAnimation& operator=(const ViewedAnimation&) = delete;

  const PlannedAnimation& plan() const { return *plan_; }
  const FrameTiming& timing() const { return plan_->timing; }
  double start() const { return plan_->timing.start; }
  double end() const { return plan_->timing.time(plan_->timing.count - 1); }

  // The objects, in the plan's order (plan().objects).
  std::size_t object_count() const { return objects_.size(); }
  const ObjectShape& shape(std::size_t object) const { return objects_[object].shape; }
  Pose pose(std::size_t object, double t) { return objects_[object].sampler.pose(t); }
  MotionRates rates(std::size_t object, double t) { return objects_[object].sampler.rates(t); }
  // Every object's pose at t, in order, as FrameState::poses holds them.
  std::vector<Pose> poses(double t);
  // Every object's position at t, as the camera planner takes them.
  const std::vector<Vec3>& positions(double t) { return positions_.positions(t); }

  // The camera at t exactly as keyframe writes it: frame i's view at frame i's time;
  // between frames i and i + 1, the view the planner gives after frame i (as it does
  // for a motion-blur sub-frame), whatever was asked before.
  CameraView camera(double t);

  // Every object's keys together.
  std::size_t key_count() const { return key_count_; }
  // The times of every object's keys, sorted, each once: the timeline's marks and the
  // stops of PageUp and PageDown.
  const std::vector<double>& key_times() const { return key_times_; }
  // The object's key segment holding t: i with t_i <= t < t_{i+1} (the last segment at
  // the end), and how many keys it has.
  std::size_t segment(std::size_t object, double t) const;
  std::size_t object_key_count(std::size_t object) const { return track(object).size(); }
  // The object's keys' places, in order.
  const std::vector<Vec3>& key_positions(std::size_t object) const {
    return objects_[object].key_positions;
  }

  // The object's trail as --trail writes it (trail_times(): every frame, or evenly
  // spaced, and each of its key times), and the times of its points.
  const std::vector<Vec3>& trail_points(std::size_t object) const {
    return objects_[object].trail_points;
  }
  const std::vector<double>& trail_times(std::size_t object) const {
    return objects_[object].trail_times;
  }
  // The camera's location at most 4096 frames evenly spaced, first and last included.
  const std::vector<Vec3>& camera_path() const { return camera_path_; }

  GroundRule ground() const;

  // The files a reload watches: those the plan was read from (PlannedAnimation::inputs:
  // for a scene file, itself and every key file, `pov` include and mesh it names); none
  // when the keys came from standard input, which cannot be read again.
  std::vector<std::string> watched_files() const;

 private:
  const Track& track(std::size_t object) const { return *plan_->objects[object].track; }

  struct Object {
    Object(const PlannedObject& planned, ObjectShape shape, const FrameTiming& timing);
    ObjectShape shape;
    Sampler sampler;
    std::vector<Vec3> key_positions;
    std::vector<Vec3> trail_points;
    std::vector<double> trail_times;
  };

  // The planner's sky state after every kCheckpointStride-th frame: a view between
  // frames is found by replaying at most that many frames from the checkpoint before.
  static constexpr std::uint64_t kCheckpointStride = 16;

  std::unique_ptr<const PlannedAnimation> plan_;
  std::vector<Object> objects_;
  std::size_t key_count_ = 0;
  std::vector<double> key_times_;
  TargetSampler positions_, replay_positions_;
  CameraPlanner planner_;               // a copy of the plan's, asked out of order
  std::vector<SkyKeeper> checkpoints_;  // state after frame k * stride
  std::vector<CameraView> checkpoint_views_;
  std::vector<Vec3> camera_path_;
};

}  // namespace keyframe::view
