// The `chase` camera: behind and above the object's direction of travel.
//
// It stands at p(t) + D (-cos(e) h(t) + sin(e) y): the framing distance D behind the
// heading h = (cos psi, 0, sin psi) and kChaseElevation above it, with world up and
// no roll. The heading psi(t) is planned over the clip, on the smoothing grid:
// 1. The direction of travel is that of the smoothed path's velocity
//    (path_smoothing.hpp, sigma = --camera-smooth but at least one frame), seen from
//    above: the heading of the horizontal velocity.
// 2. Where the object stands still (speed below 1e-6 of its fastest, or no more than
//    rounding) or moves
//    straight up or down (horizontal speed below a tenth of its speed), the heading is
//    held: the last one before, or before any motion the first one after; with no
//    motion at all, +z (the camera looks along +z, as the default view does).
// 3. The headings are unwrapped (no jump of a whole turn) and limited to turn at most
//    kChaseTurnRate: limited forwards in time and backwards, and the two averaged, so
//    that the plan anticipates a turn as much as it follows one. Both limited series
//    keep the bound, and so does their mean.
// Between grid points psi is interpolated linearly, which keeps the bound.
#pragma once

#include <vector>

#include "keyframe/base/math.hpp"
#include "keyframe/camera/path_smoothing.hpp"
#include "keyframe/motion/interpolate.hpp"

namespace keyframe {

constexpr double kChaseElevation = degrees_to_radians(20);  // radians
// Radians a second: 80 degrees, so the view turns at most cos(20) 80 = 75 degrees a
// second, 2.5 a frame at 30 fps.
constexpr double kChaseTurnRate = degrees_to_radians(80);

class ChasePlan {
 public:
  // `distance` D; `sigma` the smoothing (s); `frame_interval` 1 / fps, the least sigma.
  // Without `moves` (a clip of one frame) the camera looks along +z, as for no motion.
  // `path` the object's, or the aim of a group's.
  ChasePlan(const TimedPath& path, double distance, double sigma, double frame_interval,
            bool moves = true);
  ChasePlan(const Interpolator& interpolator, double distance, double sigma, double frame_interval,
            bool moves = true)
      : ChasePlan(interpolator_path(interpolator), distance, sigma, frame_interval, moves) {}

  double heading(double t) const;  // psi, radians, unwrapped
  Vec3 location(double t, Vec3 object_position) const {
    return location(t, object_position, distance_);
  }
  // At `distance` instead of D: a group's, which grows with it.
  Vec3 location(double t, Vec3 object_position, double distance) const;

 private:
  double start_ = 0, step_ = 1;
  double distance_;
  std::vector<double> headings_;  // psi at start_ + j step_
};

}  // namespace keyframe
