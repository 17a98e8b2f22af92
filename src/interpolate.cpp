// Interpolation stage: a pose at (segment, u).
#include "keyframe/interpolate.hpp"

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

Quat slerp(Quat q1, Quat q2, double u) {
  // The arc between the two, from atan2 rather than acos(q1.q2): accurate at every
  // angle, where acos loses half the digits near 0 and near pi.
  const double arc = 2 * std::atan2(length(q1 - q2), length(q1 + q2));
  if (arc < kSlerpLinearBelow) return normalized(q1 * (1 - u) + q2 * u);
  if (arc > kSlerpAntipodalAbove) {
    // Antipodal: any great circle joins them; take the one through a fixed
    // perpendicular of q1, so the result is deterministic and of unit length.
    const Quat p = perpendicular(q1);
    return normalized(q1 * std::cos(u * kPi) + p * std::sin(u * kPi));
  }
  const double s = std::sin(arc);
  return normalized(q1 * (std::sin((1 - u) * arc) / s) + q2 * (std::sin(u * arc) / s));
}

Quat nearer_sign(Quat from, Quat q) {
  // q and -q are the same rotation; the one on `from`'s side of the 4D sphere is
  // reached by the shorter turn (at most 180 degrees in 3D, 90 on the sphere), and
  // keeps slerp() far from its antipodal case.
  return dot(from, q) < -kHalfTurnTie ? -q : q;
}

Quat slerp_shortest(Quat q1, Quat q2, double u) { return slerp(q1, nearer_sign(q1, q2), u); }

Interpolator::Interpolator(const Track& track, const InterpolationOptions& options)
    : track_(track),
      options_(options),
      translation_(track, options.translation),
      rotation_(track, options.rotation, options.spins) {
  if (options.speed == SpeedMode::constant) arc_length_.emplace(translation_);
}

}  // namespace keyframe
