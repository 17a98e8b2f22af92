// Timing stage: t -> u mappings (CSS cubic-bezier and keywords, monotone tables).
#include "keyframe/motion/easing.hpp"

#include <algorithm>
#include <cmath>
#include <string>
#include <utility>

#include "keyframe/base/number_format.hpp"

namespace keyframe {

namespace {

// x(s) is solved to this (in x, unitless): far below CSS's 1e-7 and a frame's worth.
constexpr double kSolveTolerance = 1e-12;

// One coordinate of the Bezier from 0 to 1 with inner control values p1 and p2.
double bezier_coordinate(double p1, double p2, double s) {
  const double c = 3 * p1, b = 3 * (p2 - p1) - c, a = 1 - c - b;
  return ((a * s + b) * s + c) * s;
}

double bezier_slope(double p1, double p2, double s) {
  const double c = 3 * p1, b = 3 * (p2 - p1) - c, a = 1 - c - b;
  return (3 * a * s + 2 * b) * s + c;
}

}  // namespace

Ease Ease::cubic_bezier(double x1, double y1, double x2, double y2) {
  Ease e;
  e.kind_ = Kind::cubic_bezier;
  e.x1_ = x1;
  e.y1_ = y1;
  e.x2_ = x2;
  e.y2_ = y2;
  return e;
}

Ease Ease::monotone_table(std::vector<double> x, std::vector<double> y) {
  Ease e;
  e.kind_ = Kind::table;
  const std::size_t n = x.size();
  // Fritsch-Carlson: secant slopes, their averages as first tangents, then limited.
  std::vector<double> secant(n - 1), m(n);
  for (std::size_t k = 0; k + 1 < n; ++k) secant[k] = (y[k + 1] - y[k]) / (x[k + 1] - x[k]);
  m[0] = secant[0];
  m[n - 1] = secant[n - 2];
  for (std::size_t k = 1; k + 1 < n; ++k) {
    // Where the data turns (or is flat on one side), a non-zero tangent would overshoot.
    m[k] = secant[k - 1] * secant[k] <= 0 ? 0 : (secant[k - 1] + secant[k]) / 2;
  }
  for (std::size_t k = 0; k + 1 < n; ++k) {
    if (secant[k] == 0) {
      m[k] = m[k + 1] = 0;  // a flat stretch stays flat
      continue;
    }
    const double alpha = m[k] / secant[k], beta = m[k + 1] / secant[k];
    // Inside the circle of radius 3 the Hermite piece is monotone.
    const double r2 = alpha * alpha + beta * beta;
    if (r2 > 9) {
      const double tau = 3 / std::sqrt(r2);
      m[k] = tau * alpha * secant[k];
      m[k + 1] = tau * beta * secant[k];
    }
  }
  e.xs_ = std::move(x);
  e.ys_ = std::move(y);
  e.slopes_ = std::move(m);
  return e;
}

double Ease::operator()(double x) const {
  x = std::clamp(x, 0.0, 1.0);
  switch (kind_) {
    case Kind::linear:
      return x;
    case Kind::cubic_bezier:
      return bezier(x);
    case Kind::table:
      return table(x);
  }
  return x;
}

double Ease::bezier(double x) const {
  // The ends exactly, so keys are reached exactly.
  if (x <= 0) return 0;
  if (x >= 1) return 1;
  return bezier_coordinate(y1_, y2_, bezier_parameter(x));
}

double Ease::bezier_parameter(double x) const {
  if (x <= 0) return 0;
  if (x >= 1) return 1;
  // Newton from s = x, which converges in a few steps on any CSS curve...
  double s = x;
  for (int i = 0; i < 8; ++i) {
    const double error = bezier_coordinate(x1_, x2_, s) - x;
    if (std::fabs(error) < kSolveTolerance) return s;
    const double slope = bezier_slope(x1_, x2_, s);
    if (std::fabs(slope) < 1e-9) break;  // flat in x (x1 = 0 or x2 = 1 at an end)
    s -= error / slope;
    if (s < 0 || s > 1) break;
  }
  // ...and bisection where it does not: x(s) is monotone for x1, x2 in [0, 1].
  double lo = 0, hi = 1;
  s = x;
  for (int i = 0; i < 100 && hi - lo > kSolveTolerance; ++i) {
    if (bezier_coordinate(x1_, x2_, s) < x)
      lo = s;
    else
      hi = s;
    s = (lo + hi) / 2;
  }
  return s;
}

double Ease::slope(double x) const {
  x = std::clamp(x, 0.0, 1.0);
  switch (kind_) {
    case Kind::linear:
      return 1;
    case Kind::cubic_bezier: {
      const double s = bezier_parameter(x);
      const double dx = bezier_slope(x1_, x2_, s);
      // x(s) stands still only at an end (x1 = 0 at s = 0, x2 = 1 at s = 1): there the
      // ratio has no value, so the secant into the curve stands in for it.
      if (dx < 1e-6) {
        const double a = x < 0.5 ? x : x - kSlopeStep;
        return (bezier(a + kSlopeStep) - bezier(a)) / kSlopeStep;
      }
      return bezier_slope(y1_, y2_, s) / dx;
    }
    case Kind::table:
      return table_slope(x);
  }
  return 1;
}

double Ease::table(double x) const {
  if (x <= 0) return ys_.front();
  if (x >= 1) return ys_.back();
  const std::size_t k =
      static_cast<std::size_t>(std::upper_bound(xs_.begin(), xs_.end(), x) - xs_.begin() - 1);
  const double h = xs_[k + 1] - xs_[k];
  const double t = (x - xs_[k]) / h;
  // Cubic Hermite basis.
  const double t2 = t * t, t3 = t2 * t;
  return (2 * t3 - 3 * t2 + 1) * ys_[k] + (t3 - 2 * t2 + t) * h * slopes_[k] +
         (-2 * t3 + 3 * t2) * ys_[k + 1] + (t3 - t2) * h * slopes_[k + 1];
}

double Ease::table_slope(double x) const {
  // The piece that starts at x (the last one at x = 1): its slope going forward.
  const std::size_t k = std::min(
      static_cast<std::size_t>(std::upper_bound(xs_.begin(), xs_.end(), x) - xs_.begin() - 1),
      xs_.size() - 2);
  const double h = xs_[k + 1] - xs_[k];
  const double t = (x - xs_[k]) / h;
  // Derivatives of the cubic Hermite basis, divided by h for d/dx.
  const double t2 = t * t;
  return ((6 * t2 - 6 * t) * ys_[k] + (-6 * t2 + 6 * t) * ys_[k + 1]) / h +
         (3 * t2 - 4 * t + 1) * slopes_[k] + (3 * t2 - 2 * t) * slopes_[k + 1];
}

Ease make_ease(const EaseSpec& spec) {
  if (spec.linear) return Ease();
  return Ease::cubic_bezier(spec.x1, spec.y1, spec.x2, spec.y2);
}

Ease make_ease(EaseTable table) {
  return Ease::monotone_table(std::move(table.x), std::move(table.y));
}

}  // namespace keyframe
