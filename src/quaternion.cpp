#include "keyframe/math.hpp"

namespace keyframe {

Quat quat_from_axis_angle(Vec3 unit_axis, double radians) {
  const double half = 0.5 * radians;
  const double s = std::sin(half);
  return {std::cos(half), s * unit_axis.x, s * unit_axis.y, s * unit_axis.z};
}

Mat3 rotation_matrix(Quat q) {
  const double xx = q.x * q.x, yy = q.y * q.y, zz = q.z * q.z;
  const double xy = q.x * q.y, xz = q.x * q.z, yz = q.y * q.z;
  const double wx = q.w * q.x, wy = q.w * q.y, wz = q.w * q.z;
  Mat3 r;
  r.m = {{{1 - 2 * (yy + zz), 2 * (xy - wz), 2 * (xz + wy)},
          {2 * (xy + wz), 1 - 2 * (xx + zz), 2 * (yz - wx)},
          {2 * (xz - wy), 2 * (yz + wx), 1 - 2 * (xx + yy)}}};
  return r;
}

Vec3 rotate(Quat q, Vec3 v) {
  const Quat p{0, v.x, v.y, v.z};
  const Quat r = q * p * Quat{q.w, -q.x, -q.y, -q.z};
  return {r.x, r.y, r.z};
}

}  // namespace keyframe
