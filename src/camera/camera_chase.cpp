// The `chase` camera: a heading planned over the clip, then a place behind it.
#include "keyframe/camera/camera_chase.hpp"

#include <algorithm>
#include <cmath>

#include "keyframe/camera/path_smoothing.hpp"

namespace keyframe {

namespace {

// Below this share of the fastest speed the object counts as standing still: the
// smoothed velocity there is rounding, not a direction.
constexpr double kStillSpeedShare = 1e-6;
// And below this many times the rounding of a position over a grid step: a path that
// never moves has a "fastest speed" of rounding noise.
constexpr double kRoundingSpeedFactor = 1e9 * 2.220446049250313e-16;
// Horizontal speed below this share of the speed is travel straight up or down.
constexpr double kVerticalSpeedShare = 0.1;

// a - b wrapped into (-pi, pi].
double wrapped_difference(double a, double b) {
  double d = std::remainder(a - b, 2 * kPi);
  if (d <= -kPi) d += 2 * kPi;
  return d;
}

// Each step limited to +-limit, walking from the first element to the last (or back).
std::vector<double> rate_limited(const std::vector<double>& target, double limit, bool forward) {
  std::vector<double> out(target.size());
  const std::size_t n = target.size();
  for (std::size_t step = 0; step < n; ++step) {
    const std::size_t i = forward ? step : n - 1 - step;
    if (step == 0) {
      out[i] = target[i];
      continue;
    }
    const double previous = out[forward ? i - 1 : i + 1];
    out[i] = previous + std::clamp(target[i] - previous, -limit, limit);
  }
  return out;
}

}  // namespace

ChasePlan::ChasePlan(const TimedPath& path, double distance, double sigma, double frame_interval,
                     bool moves)
    : distance_(distance) {
  start_ = path.start;
  if (!(path.end > path.start) || !moves) {
    headings_ = {kPi / 2};  // no motion (one key): look along +z
    return;
  }
  const SmoothedPath smoothed(path, std::max(sigma, frame_interval));
  step_ = smoothed.grid_step();
  const std::size_t count = smoothed.grid_points();

  std::vector<Vec3> velocity(count);
  double fastest = 0, farthest = 0;
  for (std::size_t j = 0; j < count; ++j) {
    const double t = start_ + static_cast<double>(j) * step_;
    velocity[j] = smoothed.velocity(t);
    fastest = std::max(fastest, length(velocity[j]));
    const Vec3 p = smoothed.position(t);
    farthest = std::max({farthest, std::fabs(p.x), std::fabs(p.y), std::fabs(p.z)});
  }
  const double still_below =
      std::max(kStillSpeedShare * fastest, kRoundingSpeedFactor * farthest / step_);
  // Headings where the direction of travel is known; NaN where it is held.
  std::vector<double> target(count, std::nan(""));
  for (std::size_t j = 0; j < count; ++j) {
    const Vec3 v = velocity[j];
    const double speed = length(v), horizontal = std::hypot(v.x, v.z);
    if (speed > still_below && horizontal >= kVerticalSpeedShare * speed) {
      target[j] = std::atan2(v.z, v.x);
    }
  }
  // Held: before the first known heading, that heading; after a known one, the last.
  const auto first_known =
      std::find_if(target.begin(), target.end(), [](double psi) { return !std::isnan(psi); });
  double held = first_known == target.end() ? kPi / 2 : *first_known;
  for (std::size_t j = 0; j < count; ++j) {
    if (std::isnan(target[j])) {
      target[j] = held;
    } else {
      // Unwrapped: the turn from the last heading is the shorter one (a half turn,
      // where the object reverses, turns the positive way).
      target[j] = held + wrapped_difference(target[j], held);
      held = target[j];
    }
  }
  const double limit = kChaseTurnRate * step_;
  const std::vector<double> forward = rate_limited(target, limit, true);
  const std::vector<double> backward = rate_limited(target, limit, false);
  headings_.resize(count);
  for (std::size_t j = 0; j < count; ++j) headings_[j] = 0.5 * (forward[j] + backward[j]);
}

double ChasePlan::heading(double t) const {
  if (headings_.size() == 1) return headings_[0];
  const double x = std::max(0.0, (t - start_) / step_);
  const std::size_t j = std::min(headings_.size() - 2, static_cast<std::size_t>(x));
  const double u = std::min(1.0, x - static_cast<double>(j));
  return headings_[j] * (1 - u) + headings_[j + 1] * u;
}

Vec3 ChasePlan::location(double t, Vec3 object_position, double distance) const {
  const double psi = heading(t);
  const Vec3 behind{-std::cos(kChaseElevation) * std::cos(psi), std::sin(kChaseElevation),
                    -std::cos(kChaseElevation) * std::sin(psi)};
  return object_position + behind * distance;
}

}  // namespace keyframe
