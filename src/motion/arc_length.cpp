// Constant-speed stage: arc length tables and their inversion.
#include "keyframe/motion/arc_length.hpp"

#include <algorithm>
#include <cmath>

namespace keyframe {

namespace {

// Sub-intervals per segment. A cubic's speed |p'(u)| is smooth, so 5-point
// Gauss-Legendre over an eighth of a segment is exact to ~1e-10 relative; the
// inversion below then solves within the sub-interval to kDistanceTolerance.
constexpr int kSubdivisions = 8;
constexpr double kDistanceTolerance = 1e-12;  // relative to the whole length

// 5-point Gauss-Legendre on [-1, 1].
constexpr double kNodes[5] = {0.0, -0.5384693101056831, 0.5384693101056831, -0.9061798459386640,
                              0.9061798459386640};
constexpr double kWeights[5] = {0.5688888888888889, 0.4786286704993665, 0.4786286704993665,
                                0.2369268850561891, 0.2369268850561891};

Vec3 unit_or_zero(Vec3 v) {
  const double l = length(v);
  return l > 0 ? v * (1 / l) : Vec3{};
}

}  // namespace

double ArcLength::length_between(std::size_t segment, double u0, double u1) const {
  const double half = (u1 - u0) / 2, middle = (u0 + u1) / 2;
  double sum = 0;
  for (int k = 0; k < 5; ++k)
    sum += kWeights[k] * length(curve_.derivative(segment, middle + half * kNodes[k]));
  return sum * half;
}

ArcLength::ArcLength(const TranslationCurve& curve) : curve_(curve) {
  cumulative_.reserve(curve.segment_count() * kSubdivisions + 1);
  cumulative_.push_back(0);
  for (std::size_t s = 0; s < curve.segment_count(); ++s) {
    for (int k = 0; k < kSubdivisions; ++k) {
      const double u0 = static_cast<double>(k) / kSubdivisions;
      const double u1 = static_cast<double>(k + 1) / kSubdivisions;
      cumulative_.push_back(cumulative_.back() + length_between(s, u0, u1));
    }
  }
}

double ArcLength::key_distance(std::size_t key) const { return cumulative_[key * kSubdivisions]; }

ArcLength::Place ArcLength::locate(double distance, std::size_t& cursor) const {
  const std::size_t intervals = cumulative_.size() - 1;
  distance = std::clamp(distance, 0.0, total());
  if (cursor >= intervals || cumulative_[cursor] > distance) {
    // Going back: a binary search (the streaming case only moves forward).
    cursor = static_cast<std::size_t>(
        std::upper_bound(cumulative_.begin(), cumulative_.end(), distance) - cumulative_.begin());
    cursor = cursor == 0 ? 0 : cursor - 1;
  }
  while (cursor + 1 < intervals && cumulative_[cursor + 1] <= distance) ++cursor;
  const std::size_t segment = cursor / kSubdivisions;
  const double step = 1.0 / kSubdivisions;
  const double lo0 = static_cast<double>(cursor % kSubdivisions) * step;
  const double target = distance - cumulative_[cursor];
  const double span = cumulative_[cursor + 1] - cumulative_[cursor];
  if (span <= 0) return {segment, lo0};  // a segment between equal keys
  // Solve length(lo0, u) = target: Newton (the derivative is the speed), kept inside
  // the bracket by bisection where a step would leave it.
  double lo = lo0, hi = lo0 + step;
  double u = lo0 + step * (target / span);
  const double tolerance = kDistanceTolerance * std::max(1.0, total());
  for (int i = 0; i < 50; ++i) {
    const double error = length_between(segment, lo0, u) - target;
    if (std::fabs(error) <= tolerance) break;
    if (error < 0)
      lo = u;
    else
      hi = u;
    const double speed = length(curve_.derivative(segment, u));
    const double newton = speed > 0 ? u - error / speed : -1;
    u = newton > lo && newton < hi ? newton : (lo + hi) / 2;
  }
  return {segment, u};
}

Vec3 ArcLength::position(double distance, std::size_t& cursor) const {
  const std::size_t last = curve_.segment_count() - 1;
  if (distance < 0) {
    return curve_.position(0, 0) + unit_or_zero(curve_.derivative(0, 0)) * distance;
  }
  if (distance > total()) {
    return curve_.position(last, 1) +
           unit_or_zero(curve_.derivative(last, 1)) * (distance - total());
  }
  const Place place = locate(distance, cursor);
  return curve_.position(place.segment, place.u);
}

}  // namespace keyframe
