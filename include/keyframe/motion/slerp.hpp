// Spherical linear interpolation between unit quaternions, and the choice of sign
// that makes it the shorter turn.
#pragma once

#include "keyframe/base/math.hpp"

namespace keyframe {

// Spherical linear interpolation on the great arc from unit q1 (u = 0) to unit q2
// (u = 1), at constant angular speed. This is the plain formula: when q1.q2 < 0 it
// takes the long way round; slerp_shortest() is what animates a rotation.
Quat slerp(Quat q1, Quat q2, double u);

// The part of slerp(q1, q2, u) that does not depend on u, computed once: a curve that
// samples one arc at many u (slerp between two keys) keeps one of these per arc, and
// each sample then costs one sincos and a few products.
class SlerpArc {
 public:
  SlerpArc() = default;
  SlerpArc(Quat from, Quat to);
  Quat at(double u) const;  // slerp(from, to, u)

 private:
  enum class Kind { linear, antipodal, arc };
  Kind kind_ = Kind::linear;
  Quat from_, to_;
  double arc_ = 0;          // radians on the 4D sphere
  double cos_arc_ = 1;      // cos(arc_)
  double inv_sin_arc_ = 0;  // 1 / sin(arc_)
};

// |q1.q2| at or below this is a tie: the rotations are 180 degrees apart to within
// 2e-12 radians (1.2e-10 degrees), and either way round is as short.
constexpr double kHalfTurnTie = 1e-12;

// q or -q (the same rotation), whichever is reached from `from` by the shorter turn.
// A tie (|from.q| <= kHalfTurnTie, keys 180 degrees apart) keeps q as given, so the
// turn is conj(from) * q as converted from axis/angle: for two keys about one axis
// whose angles differ by exactly +-180 degrees, the way the angle was written. Without
// the tie rule, rounding (cos 90 degrees = 6e-17) would pick the way.
Quat nearer_sign(Quat from, Quat q);

// slerp on the shortest arc between the rotations q1 and q2: slerp(q1,
// nearer_sign(q1, q2), u). Turns by at most 180 degrees.
Quat slerp_shortest(Quat q1, Quat q2, double u);

}  // namespace keyframe
