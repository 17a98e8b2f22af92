#include "keyframe/base/math.hpp"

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

Quat quat_from_rotation(const Mat3& r) {
  const auto& m = r.m;
  const double trace = m[0][0] + m[1][1] + m[2][2];
  Quat q;
  // Shepperd's choice: divide by the largest of 4w^2, 4x^2, 4y^2, 4z^2, never by a
  // small one (a half turn has w = 0).
  if (trace >= m[0][0] && trace >= m[1][1] && trace >= m[2][2]) {
    const double s = 2 * std::sqrt(1 + trace);  // 4w
    q = {s / 4, (m[2][1] - m[1][2]) / s, (m[0][2] - m[2][0]) / s, (m[1][0] - m[0][1]) / s};
  } else if (m[0][0] >= m[1][1] && m[0][0] >= m[2][2]) {
    const double s = 2 * std::sqrt(1 + m[0][0] - m[1][1] - m[2][2]);  // 4x
    q = {(m[2][1] - m[1][2]) / s, s / 4, (m[0][1] + m[1][0]) / s, (m[0][2] + m[2][0]) / s};
  } else if (m[1][1] >= m[2][2]) {
    const double s = 2 * std::sqrt(1 + m[1][1] - m[0][0] - m[2][2]);  // 4y
    q = {(m[0][2] - m[2][0]) / s, (m[0][1] + m[1][0]) / s, s / 4, (m[1][2] + m[2][1]) / s};
  } else {
    const double s = 2 * std::sqrt(1 + m[2][2] - m[0][0] - m[1][1]);  // 4z
    q = {(m[1][0] - m[0][1]) / s, (m[0][2] + m[2][0]) / s, (m[1][2] + m[2][1]) / s, s / 4};
  }
  q = normalized(q);
  return q.w < 0 ? -q : q;
}

Vec3 rotate(Quat q, Vec3 v) {
  const Quat p{0, v.x, v.y, v.z};
  const Quat r = q * p * Quat{q.w, -q.x, -q.y, -q.z};
  return {r.x, r.y, r.z};
}

}  // namespace keyframe
