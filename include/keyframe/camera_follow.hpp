// The `frame` camera's path: travelling with the object, more calmly than it.
//
// The rigid camera would stand at p(t) + D d: the object's origin plus the distance
// D at which the nominal lens frames it, along the unit --camera-direction d. The
// planned camera stands at
//
//     c(t) = p(t) + D d + k (s(t) - p(t))
//
// with s the object's path smoothed over the clip (path_smoothing.hpp) and one
// strength k in [0, 1] for the whole clip, the largest for which
// - the camera stays within kFollowReach D of its rigid place, so the distance to
//   the object stays within (1 -+ kFollowReach) D and the object far outside the lens;
// - the view, which points along -(D d + k (s - p)), turns at most kFollowTurnRate:
//   k |d(s - p)/dt| <= kFollowTurnRate (1 - kFollowReach) D.
// Where the object moves fast for its size, k < 1 and the camera holds closer to the
// rigid place: a steady view matters more than a calm camera path. With k = 1 (most
// paths) the camera moves along the smoothed path: at a corner of a linear path its
// second difference is the object's spread over about a second instead of one frame.
// At the first and last key, and wherever the object moves in a straight line at
// constant speed, c = p + D d exactly (path_smoothing.hpp). The lens absorbs what the
// distance varies (camera.hpp), so the object keeps its size.
#pragma once

#include <optional>

#include "keyframe/interpolate.hpp"
#include "keyframe/math.hpp"
#include "keyframe/path_smoothing.hpp"

namespace keyframe {

// How far the camera may stray from its rigid place, as a share of the distance.
constexpr double kFollowReach = 0.25;
// How fast the view direction may turn, radians a second (60 degrees: 2 a frame at
// 30 fps).
constexpr double kFollowTurnRate = degrees_to_radians(60);

class FollowPlan {
 public:
  // `distance` D, `direction` d (unit), `sigma` the smoothing in seconds (0: rigid).
  FollowPlan(const Interpolator& interpolator, double distance, Vec3 direction, double sigma);

  Vec3 location(double t, Vec3 object_position) const;
  double strength() const { return strength_; }  // k

 private:
  Vec3 offset_;  // D d
  std::optional<SmoothedPath> smoothed_;
  double strength_ = 0;
};

}  // namespace keyframe
