// Slerp: the arc between two unit quaternions, and points along it.
#include "keyframe/motion/slerp.hpp"

#include <cmath>

namespace keyframe {

namespace {

// Below this arc (radians on the 4D sphere) slerp's weights sin((1-u)a)/sin(a) and
// sin(ua)/sin(a) equal the linear ones 1-u and u to within a^2/6 < 2e-13, while
// dividing by sin(a) would amplify rounding: use normalised lerp instead.
constexpr double kSlerpLinearBelow = 1e-6;  // radians
// Above this arc q2 is (nearly) -q1: the great circle through them is not unique
// and sin(a) -> 0. Only the plain slerp() can get here; see below.
constexpr double kSlerpAntipodalAbove = kPi - 1e-6;  // radians

// A unit quaternion perpendicular to q (4D dot product 0).
Quat perpendicular(Quat q) { return {-q.x, q.w, -q.z, q.y}; }

}  // namespace

SlerpArc::SlerpArc(Quat from, Quat to) : from_(from), to_(to) {
  // The chords a = |q1 - q2| = 2 sin(arc / 2) and b = |q1 + q2| = 2 cos(arc / 2) give
  // the arc accurately at every angle, where acos(q1.q2) loses half the digits near 0;
  // and its sine and cosine without another call. Of the two, the one below 1 / sqrt 2
  // goes to asin or acos, where both are well conditioned (and three times faster
  // than atan2(a, b), which gives the same angle).
  const double a = length(from - to), b = length(from + to);
  arc_ = 2 * (a < b ? std::asin(0.5 * a) : std::acos(0.5 * b));
  if (arc_ < kSlerpLinearBelow) {
    kind_ = Kind::linear;
  } else if (arc_ > kSlerpAntipodalAbove) {
    kind_ = Kind::antipodal;
  } else {
    kind_ = Kind::arc;
    cos_arc_ = (b * b - a * a) * 0.25;
    inv_sin_arc_ = 2 / (a * b);
  }
}

Quat SlerpArc::at(double u) const {
  switch (kind_) {
    case Kind::linear:
      return normalized(from_ * (1 - u) + to_ * u);
    case Kind::antipodal: {
      // Antipodal: any great circle joins them; take the one through a fixed
      // perpendicular of `from`, so the result is deterministic and of unit length.
      const Quat p = perpendicular(from_);
      return normalized(from_ * std::cos(u * kPi) + p * std::sin(u * kPi));
    }
    case Kind::arc:
      break;
  }
  // sin((1 - u) arc) / sin(arc) = cos(u arc) - cos(arc) sin(u arc) / sin(arc): one
  // sincos instead of three sines.
  const double angle = u * arc_;
  const double s = std::sin(angle), c = std::cos(angle);
  const double to_weight = s * inv_sin_arc_;
  const double from_weight = c - cos_arc_ * to_weight;
  // Unit to rounding (the weights are exact for unit ends), so no normalisation.
  return from_ * from_weight + to_ * to_weight;
}

Quat slerp(Quat q1, Quat q2, double u) { return SlerpArc(q1, q2).at(u); }

Quat nearer_sign(Quat from, Quat q) {
  // q and -q are the same rotation; the one on `from`'s side of the 4D sphere is
  // reached by the shorter turn (at most 180 degrees in 3D, 90 on the sphere), and
  // keeps slerp() far from its antipodal case.
  return dot(from, q) < -kHalfTurnTie ? -q : q;
}

Quat slerp_shortest(Quat q1, Quat q2, double u) { return slerp(q1, nearer_sign(q1, q2), u); }

}  // namespace keyframe
