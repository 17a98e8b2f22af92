// The object's path low-pass filtered over the whole clip, for cameras that move
// more calmly than the object (frame) or turn more calmly (chase).
//
// s(t) = integral of g(tau) p~(t - tau) dtau, g the Gaussian of standard deviation
// sigma (seconds), cut off at 4 sigma and normalised. Since the whole clip is known
// the filter is centred (no lag), unlike the damping of a real-time camera.
//
// The ends: p~ is p continued past both ends by point reflection,
//   p~(a - s) = 2 p(a) - p~(a + s),   p~(b + s) = 2 p(b) - p~(b - s),
// over the key times [a, b] (repeated as often as a long kernel needs: p~(t + 2T) =
// p~(t) + 2 (p(b) - p(a)), T = b - a). So
// - s passes through p at both ends: s(a) = p(a), s(b) = p(b) (the kernel is even);
// - motion along a straight line at constant speed is left exactly as it is, ends
//   included (the continuation of a line is the line);
// - s is as smooth as g: a corner of p becomes a curve about sigma long.
//
// It is computed once on a uniform grid of step at most sigma / 8, with the first and
// the last key on grid points (the convolution as a sum over the grid), and evaluated between grid
// points by the uniform Catmull-Rom cubic through the four nearest: a Gaussian-smoothed path is
// bandlimited, so the cubic matches it far below a millionth of the corner it rounds. The grid
// holds at most kMaxSmoothingGridPoints points; a longer clip gets a coarser grid and a sigma of at
// least 8 of its steps (a clip of days with a smoothing of milliseconds). A clip shorter than
// sigma / 8 is smoothed with sigma = 8 T instead: either way s is the straight line between its
// ends, and the kernel stays within 129 grid points.
#pragma once

#include <cstddef>
#include <functional>
#include <vector>

#include "keyframe/base/math.hpp"
#include "keyframe/motion/interpolate.hpp"

namespace keyframe {

constexpr std::size_t kMaxSmoothingGridPoints = std::size_t{1} << 19;

// A path over the clip [start, end]: where it is at any time, asked mostly in increasing
// time (so `position` may keep a Sampler). An object's, or the aim of a group's
// (camera_target.hpp).
struct TimedPath {
  double start = 0, end = 0;
  std::function<Vec3(double)> position;
};

// The object's path over its keys.
TimedPath interpolator_path(const Interpolator& interpolator);

class SmoothedPath {
 public:
  // The path must span a time (end > start); sigma > 0, in seconds.
  SmoothedPath(const TimedPath& path, double sigma);
  SmoothedPath(const Interpolator& interpolator, double sigma)
      : SmoothedPath(interpolator_path(interpolator), sigma) {}

  Vec3 position(double t) const;  // s(t); t is held to [a, b]
  Vec3 velocity(double t) const;  // ds/dt

  // Over the grid points: the largest distance |s - p| of the smoothed path from the
  // object's, and the largest rate at which that offset changes, |d(s - p)/dt|
  // (between neighbouring grid points), in units and units a second.
  double largest_offset() const { return largest_offset_; }
  double largest_offset_rate() const { return largest_offset_rate_; }

  double sigma() const { return sigma_; }
  double grid_step() const { return step_; }
  // Grid points from the first key (point 0) to the last, which is a grid point too.
  std::size_t grid_points() const { return samples_.size() - 2; }

 private:
  struct Cubic {
    Vec3 c0, c1, c2, c3;  // s = c0 + c1 u + c2 u^2 + c3 u^3 on the grid interval
    double u;             // where t falls in it, 0 .. 1
  };
  Cubic cubic_at(double t) const;

  double start_, end_, step_, sigma_;
  std::vector<Vec3> samples_;  // s at start_ + (j - 1) step_, j = 0 .. M + 2
  double largest_offset_ = 0, largest_offset_rate_ = 0;
};

}  // namespace keyframe
