// Small fixed-size vector, quaternion and matrix types.
//
// Conventions (see docs/conventions.md):
// - Vec3 is a point or direction in POV-Ray world coordinates (left-handed, y up).
// - Quat is [w, (x, y, z)]; a rotation by theta about unit axis a is
//   [cos(theta/2), sin(theta/2) a].
// - Mat3 is row-major and acts on column vectors: v' = M v. Its columns are the
//   images of the basis vectors x, y and z. POV-Ray's `matrix` keyword wants
//   those images as its first three triples (row vectors), i.e. M transposed.
#pragma once

#include <array>
#include <cmath>

namespace keyframe {

struct Vec3 {
  double x = 0, y = 0, z = 0;
};

constexpr Vec3 operator+(Vec3 a, Vec3 b) { return {a.x + b.x, a.y + b.y, a.z + b.z}; }
constexpr Vec3 operator-(Vec3 a, Vec3 b) { return {a.x - b.x, a.y - b.y, a.z - b.z}; }
constexpr Vec3 operator*(Vec3 a, double s) { return {a.x * s, a.y * s, a.z * s}; }
constexpr Vec3 operator*(double s, Vec3 a) { return a * s; }
constexpr double dot(Vec3 a, Vec3 b) { return a.x * b.x + a.y * b.y + a.z * b.z; }
constexpr Vec3 cross(Vec3 a, Vec3 b) {
  return {a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x};
}
inline double length(Vec3 a) { return std::sqrt(dot(a, a)); }
// a scaled to length 1; a must not be zero.
inline Vec3 normalized(Vec3 a) { return a * (1.0 / length(a)); }
inline Vec3 component_min(Vec3 a, Vec3 b) {
  return {std::fmin(a.x, b.x), std::fmin(a.y, b.y), std::fmin(a.z, b.z)};
}
inline Vec3 component_max(Vec3 a, Vec3 b) {
  return {std::fmax(a.x, b.x), std::fmax(a.y, b.y), std::fmax(a.z, b.z)};
}

// Linear interpolation: exactly a at u = 0 and exactly b at u = 1 (the form
// a + (b - a) u can miss b by an ulp).
inline Vec3 lerp(Vec3 a, Vec3 b, double u) { return a * (1 - u) + b * u; }

struct Quat {
  double w = 1, x = 0, y = 0, z = 0;
};

constexpr Quat operator+(Quat a, Quat b) { return {a.w + b.w, a.x + b.x, a.y + b.y, a.z + b.z}; }
constexpr Quat operator-(Quat a, Quat b) { return {a.w - b.w, a.x - b.x, a.y - b.y, a.z - b.z}; }
constexpr Quat operator-(Quat a) { return {-a.w, -a.x, -a.y, -a.z}; }
constexpr Quat operator*(Quat a, double s) { return {a.w * s, a.x * s, a.y * s, a.z * s}; }
constexpr Quat operator*(double s, Quat a) { return a * s; }
constexpr double dot(Quat a, Quat b) { return a.w * b.w + a.x * b.x + a.y * b.y + a.z * b.z; }
inline double length(Quat a) { return std::sqrt(dot(a, a)); }
inline Quat normalized(Quat a) { return a * (1.0 / length(a)); }

// Hamilton product: (a * b) rotates by b first, then by a.
constexpr Quat operator*(Quat a, Quat b) {
  // clang-format off
  return {a.w * b.w - a.x * b.x - a.y * b.y - a.z * b.z,
          a.w * b.x + a.x * b.w + a.y * b.z - a.z * b.y,
          a.w * b.y - a.x * b.z + a.y * b.w + a.z * b.x,
          a.w * b.z + a.x * b.y - a.y * b.x + a.z * b.w};
  // clang-format on
}

struct Mat3 {
  std::array<std::array<double, 3>, 3> m{{{1, 0, 0}, {0, 1, 0}, {0, 0, 1}}};
  Vec3 column(int c) const { return {m[0][c], m[1][c], m[2][c]}; }
};

constexpr Vec3 operator*(const Mat3& a, Vec3 v) {
  return {a.m[0][0] * v.x + a.m[0][1] * v.y + a.m[0][2] * v.z,
          a.m[1][0] * v.x + a.m[1][1] * v.y + a.m[1][2] * v.z,
          a.m[2][0] * v.x + a.m[2][1] * v.y + a.m[2][2] * v.z};
}

// Unit quaternion for a rotation of `radians` about `unit_axis` (which must already
// have length 1): [cos(theta/2), sin(theta/2) * axis].
Quat quat_from_axis_angle(Vec3 unit_axis, double radians);

// Rotation matrix of a unit quaternion, acting on column vectors.
Mat3 rotation_matrix(Quat unit);

// The unit quaternion of a rotation matrix (orthonormal, determinant 1), w >= 0.
Quat quat_from_rotation(const Mat3& r);

// v rotated by the unit quaternion q (q v q^-1).
Vec3 rotate(Quat unit, Vec3 v);

constexpr double kPi = 3.14159265358979323846;
constexpr double degrees_to_radians(double degrees) { return degrees * (kPi / 180.0); }

}  // namespace keyframe
