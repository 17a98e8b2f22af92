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
// rigid place: a steady view matters more than a calm camera path. Both bounds are
// measured at the smoothing's grid points, and between them the offset may be larger:
// a clip shorter than a grid step lies wholly between its two points, which are its
// ends, where s = p. So k is also held to
//   k |s(t) - p(t)| <= kFollowViewReach D
// where views are taken: at every kFollowViewSamples-th of a frame, from the first frame
// to half a frame past the last, which holds the frames and, within a sixteenth of a
// frame, every sub-frame of any motion blur (the same times with a blur or without, so a
// blurred run's frames have the camera of one without). The camera is then about
// (1 - kFollowViewReach) D = D / 2 from the object at the nearest, however fast it moves
// between grid points. D frames the object with the nominal 40-degree lens, so it is at
// least r / sin(20 degrees), 2.9 radii: half of it is still far outside the object, and
// framed by a lens under 90 degrees high. (The camera planner checks every view itself.) With k = 1 (most
// paths) the camera moves along the smoothed path: at a corner of a linear path its
// second difference is the object's spread over about a second instead of one frame.
// At the first and last key, and wherever the object moves in a straight line at
// constant speed, c = p + D d exactly (path_smoothing.hpp). The lens absorbs what the
// distance varies (camera.hpp), so the object keeps its size.
#pragma once

#include <optional>

#include "keyframe/base/math.hpp"
#include "keyframe/camera/path_smoothing.hpp"
#include "keyframe/motion/interpolate.hpp"

namespace keyframe {

// How far the camera may stray from its rigid place, as a share of the distance: at
// the grid points (the plan), and at every view (the bound no view may pass).
constexpr double kFollowReach = 0.25;
constexpr double kFollowViewReach = 0.5;
constexpr int kFollowViewSamples = 8;  // a frame interval
// How fast the view direction may turn, radians a second (60 degrees: 2 a frame at
// 30 fps).
constexpr double kFollowTurnRate = degrees_to_radians(60);

class FollowPlan {
 public:
  // `distance` D, `direction` d (unit), `sigma` the smoothing in seconds (0: rigid).
  // For a group, `path` is the aim's and D the least distance over the clip: the bounds
  // hold with it, and so with any larger distance.
  FollowPlan(const TimedPath& path, double distance, Vec3 direction, double sigma);
  FollowPlan(const Interpolator& interpolator, double distance, Vec3 direction, double sigma)
      : FollowPlan(interpolator_path(interpolator), distance, direction, sigma) {}

  Vec3 location(double t, Vec3 object_position) const {
    return location(t, object_position, distance_);
  }
  // At the distance `distance` (>= D) at t: a group's, which grows with it (a dolly).
  Vec3 location(double t, Vec3 object_position, double distance) const;
  double strength() const { return strength_; }  // k

  // |s(t) - p(t)| for the object at `object_position` = p(t): 0 for the rigid camera.
  double smoothing_offset(double t, Vec3 object_position) const;
  // Holds k to the view bound above, `largest_view_offset` the largest smoothing_offset()
  // at the times above.
  void hold_views_within_reach(double largest_view_offset);

 private:
  Vec3 direction_;   // d
  double distance_;  // D
  std::optional<SmoothedPath> smoothed_;
  double strength_ = 0;
};

}  // namespace keyframe
