// Timing curves: the mapping from time to curve parameter (slow in / fast out).
//
// An Ease maps x in [0, 1] to y, with y(0) = 0 and y(1) = 1. y may leave [0, 1] in
// between (an overshooting curve): the animation then runs past a key and back.
#pragma once

#include <vector>

#include "keyframe/input/ease_spec.hpp"
#include "keyframe/input/ease_table.hpp"

namespace keyframe {

// Step in x (unitless) of the secant that stands in for a slope that has no value (a
// vertical or 0/0 tangent at an end): small against any timing a frame can show.
constexpr double kSlopeStep = 1e-7;

class Ease {
 public:
  // y = x.
  Ease() = default;

  // CSS cubic-bezier(x1, y1, x2, y2): the Bezier curve from (0, 0) to (1, 1) with
  // control points (x1, y1) and (x2, y2); x1 and x2 must be in [0, 1], which makes
  // x(s) monotone, so y is a function of x: solve x(s) = x for s, answer y(s).
  static Ease cubic_bezier(double x1, double y1, double x2, double y2);

  // A monotone cubic (Fritsch-Carlson) through points (x_k, y_k), x strictly
  // increasing from 0 to 1, y_0 = 0 and y_n = 1 (as parse_ease_table checks an EaseTable).
  // Between two points it never leaves the range of their y values, so a monotone
  // table gives a monotone mapping.
  static Ease monotone_table(std::vector<double> x, std::vector<double> y);

  bool is_linear() const { return kind_ == Kind::linear; }
  // y for x in [0, 1] (x is clamped to that range).
  double operator()(double x) const;
  // dy/dx at x in [0, 1] (clamped), from the curve's own formula: the rate at which a
  // timing curve moves u, for speeds. At the ends it is the one-sided slope inside
  // [0, 1]; where a cubic-bezier's x(s) stands still (x1 = 0 at x = 0, x2 = 1 at x = 1)
  // the slope dy/ds / dx/ds has no value, and the secant over kSlopeStep is used.
  double slope(double x) const;

 private:
  enum class Kind { linear, cubic_bezier, table };
  double bezier(double x) const;
  double bezier_parameter(double x) const;  // s with x(s) = x
  double table(double x) const;
  double table_slope(double x) const;

  Kind kind_ = Kind::linear;
  double x1_ = 0, y1_ = 0, x2_ = 1, y2_ = 1;
  std::vector<double> xs_, ys_, slopes_;
};

// The timing curve of an --ease spec, or of a table (input/).
Ease make_ease(const EaseSpec& spec);
Ease make_ease(EaseTable table);

}  // namespace keyframe
