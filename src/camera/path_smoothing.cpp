// Path smoothing for the camera stage: a centred Gaussian over the whole clip.
#include "keyframe/camera/path_smoothing.hpp"

#include <algorithm>
#include <cmath>

#include "keyframe/motion/sampler.hpp"

namespace keyframe {

namespace {

// The kernel reaches 4 sigma each side: what lies beyond weighs 6e-5 of the whole.
constexpr double kKernelReach = 4;  // sigma
// Grid points per sigma: the Catmull-Rom cubic between them stays within a millionth
// of the smoothed path (a Gaussian-smoothed path has no detail finer than sigma).
constexpr double kGridPerSigma = 8;

// The path continued past [a, b] by point reflection at both ends (see the
// header): p~(t + 2T) = p~(t) + 2 (p(b) - p(a)), and p~(a - s) = 2 p(a) - p(a + s).
class ContinuedPath {
 public:
  ContinuedPath(const TimedPath& path, double a, double b) : path_(path), a_(a), b_(b) {
    pa_ = path_.position(a);
    pb_ = path_.position(b);
  }
  Vec3 at(double t) {
    const double period = 2 * (b_ - a_);
    // Whole periods first, so that a kernel far longer than the clip costs nothing more.
    const double n = std::floor((t - (a_ - (b_ - a_))) / period);
    const double local = t - n * period;  // in [a - T, b)
    const Vec3 shift = (pb_ - pa_) * (2 * n);
    if (local < a_) return shift + pa_ * 2 - path_.position(std::min(b_, 2 * a_ - local));
    return shift + path_.position(local);
  }

 private:
  const TimedPath& path_;
  double a_, b_;
  Vec3 pa_, pb_;
};

}  // namespace

TimedPath interpolator_path(const Interpolator& interpolator) {
  return {interpolator.track().start_time(), interpolator.track().end_time(),
          [sampler = Sampler(interpolator)](double t) mutable { return sampler.position(t); }};
}

SmoothedPath::SmoothedPath(const TimedPath& path_to_smooth, double sigma)
    : start_(path_to_smooth.start),
      end_(path_to_smooth.end),
      step_(sigma / kGridPerSigma),
      sigma_(sigma) {
  const double duration = end_ - start_;
  // A clip much shorter than the smoothing: its continuation is the line through both
  // ends plus a part that repeats every 2 T and averages to nothing, so any sigma of
  // more than a few T gives that line. 8 T gives it too (the repeating part is damped
  // by e^-300), with a kernel of at most 129 grid points however short the clip (a
  // clip of 1e-310 s once asked for 1e310 of them: found by make fuzz).
  sigma_ = std::min(sigma_, kGridPerSigma * duration);
  step_ = sigma_ / kGridPerSigma;
  // Whole steps from the first key to the last, so that both ends are grid points
  // (where s = p exactly: the continuation is symmetric about them).
  double grid_intervals = std::ceil(duration / step_);
  if (!(grid_intervals <= static_cast<double>(kMaxSmoothingGridPoints))) {
    // A clip too long for its smoothing: a coarser grid, and sigma no finer than it.
    grid_intervals = static_cast<double>(kMaxSmoothingGridPoints);
  }
  grid_intervals = std::max(1.0, grid_intervals);
  step_ = duration / grid_intervals;
  sigma_ = std::max(sigma_, kGridPerSigma * step_);
  const long m = static_cast<long>(grid_intervals);
  const long reach = static_cast<long>(std::ceil(kKernelReach * sigma_ / step_));
  std::vector<double> weights(2 * reach + 1);
  double total = 0;
  for (long k = -reach; k <= reach; ++k) {
    const double z = static_cast<double>(k) * step_ / sigma_;
    total += weights[k + reach] = std::exp(-0.5 * z * z);
  }
  for (double& w : weights) w /= total;  // sums to 1: a still object stays still

  // The continued path at grid points j - reach .. j + reach, in a ring: each point is
  // sampled once, in increasing time.
  ContinuedPath path(path_to_smooth, start_, end_);
  const long window = 2 * reach + 1;
  std::vector<Vec3> ring(window);
  auto slot = [window](long j) {
    return static_cast<std::size_t>(((j % window) + window) % window);
  };
  auto grid_time = [this](long j) { return start_ + static_cast<double>(j) * step_; };
  for (long j = -1 - reach; j < -1 + reach; ++j) ring[slot(j)] = path.at(grid_time(j));
  samples_.reserve(static_cast<std::size_t>(m + 3));
  Vec3 previous_offset;
  for (long j = -1; j <= m + 1; ++j) {
    ring[slot(j + reach)] = path.at(grid_time(j + reach));
    Vec3 sum;
    for (long k = -reach; k <= reach; ++k) sum = sum + ring[slot(j + k)] * weights[k + reach];
    samples_.push_back(sum);
    const Vec3 offset = sum - ring[slot(j)];
    if (j >= 0 && j <= m) {
      largest_offset_ = std::max(largest_offset_, length(offset));
      if (j > 0) {
        largest_offset_rate_ =
            std::max(largest_offset_rate_, length(offset - previous_offset) / step_);
      }
    }
    previous_offset = offset;
  }
}

SmoothedPath::Cubic SmoothedPath::cubic_at(double t) const {
  const std::size_t last = samples_.size() - 4;
  const double x = (std::clamp(t, start_, end_) - start_) / step_;
  const std::size_t j = std::min(last, static_cast<std::size_t>(x));
  const Vec3 p0 = samples_[j], p1 = samples_[j + 1], p2 = samples_[j + 2], p3 = samples_[j + 3];
  // The uniform Catmull-Rom cubic through p1 (u = 0) and p2 (u = 1).
  return {p1, (p2 - p0) * 0.5, p0 - p1 * 2.5 + p2 * 2 - p3 * 0.5, (p3 - p0) * 0.5 + (p1 - p2) * 1.5,
          x - static_cast<double>(j)};
}

Vec3 SmoothedPath::position(double t) const {
  const Cubic c = cubic_at(t);
  return c.c0 + (c.c1 + (c.c2 + c.c3 * c.u) * c.u) * c.u;
}

Vec3 SmoothedPath::velocity(double t) const {
  const Cubic c = cubic_at(t);
  return (c.c1 + (c.c2 * 2 + c.c3 * (3 * c.u)) * c.u) * (1 / step_);
}

}  // namespace keyframe
