// Shared helpers for the unit tests: tolerances with their units, and comparisons
// that treat q and -q as the same rotation.
#pragma once

#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <string>

#include "keyframe/base/math.hpp"

namespace keyframe::test {

// Quaternion components and matrix entries (unitless): a few ulps of 1, times the
// handful of operations between input and result.
constexpr double kUnitTolerance = 1e-12;
// Positions, in scene units, for coordinates of order 1..10.
constexpr double kPositionTolerance = 1e-12;
// Angles, in radians.
constexpr double kAngleTolerance = 1e-9;

// The angle of the rotation taking a to b (radians, in [0, pi]): 0 for q and -q.
inline double rotation_angle_between(Quat a, Quat b) {
  const double d = std::fabs(dot(a, b));
  return 2 * std::acos(std::fmin(1.0, d));
}

inline ::testing::AssertionResult same_rotation(Quat a, Quat b, double tolerance = kUnitTolerance) {
  // Compare as 4-vectors up to sign: robust where acos near 1 is not.
  const double plus = length(a - b), minus = length(a + b);
  if (std::fmin(plus, minus) <= tolerance) return ::testing::AssertionSuccess();
  return ::testing::AssertionFailure()
         << "[" << a.w << ", " << a.x << ", " << a.y << ", " << a.z << "] and [" << b.w << ", "
         << b.x << ", " << b.y << ", " << b.z << "] differ by " << std::fmin(plus, minus)
         << " (up to sign)";
}

inline ::testing::AssertionResult near_vec(Vec3 a, Vec3 b, double tolerance) {
  const double d = length(a - b);
  if (d <= tolerance) return ::testing::AssertionSuccess();
  return ::testing::AssertionFailure()
         << "<" << a.x << ", " << a.y << ", " << a.z << "> and <" << b.x << ", " << b.y << ", "
         << b.z << "> are " << d << " apart";
}

// The Barry-Goldman pyramid, as published: three levels of linear blends of p0..p3
// over the knots t0..t3, evaluated at t in [t1, t2]. The Catmull-Rom spline with those
// knots, with no tangents in sight: an independent form to test the curves against.
inline Vec3 barry_goldman(const Vec3 (&p)[4], const double (&k)[4], double t) {
  const Vec3 a1 = p[0] * ((k[1] - t) / (k[1] - k[0])) + p[1] * ((t - k[0]) / (k[1] - k[0]));
  const Vec3 a2 = p[1] * ((k[2] - t) / (k[2] - k[1])) + p[2] * ((t - k[1]) / (k[2] - k[1]));
  const Vec3 a3 = p[2] * ((k[3] - t) / (k[3] - k[2])) + p[3] * ((t - k[2]) / (k[3] - k[2]));
  const Vec3 b1 = a1 * ((k[2] - t) / (k[2] - k[0])) + a2 * ((t - k[0]) / (k[2] - k[0]));
  const Vec3 b2 = a2 * ((k[3] - t) / (k[3] - k[1])) + a3 * ((t - k[1]) / (k[3] - k[1]));
  return b1 * ((k[2] - t) / (k[2] - k[1])) + b2 * ((t - k[1]) / (k[2] - k[1]));
}

// Seeded, so every run tests the same inputs.
struct Random {
  std::mt19937_64 engine{20261213};
  double uniform(double lo, double hi) {
    return std::uniform_real_distribution<double>(lo, hi)(engine);
  }
  Vec3 unit_vector() {
    for (;;) {
      const Vec3 v{uniform(-1, 1), uniform(-1, 1), uniform(-1, 1)};
      const double l = length(v);
      if (l > 0.1 && l <= 1) return v * (1 / l);
    }
  }
  Quat rotation() { return quat_from_axis_angle(unit_vector(), uniform(-2 * kPi, 2 * kPi)); }
};

// The share of the image height filled by a sphere of radius r whose centre lies on
// the view axis at distance d > r, for a lens whose vertical half angle has tangent
// `tan_half_vertical`, found by brute force rather than by formula: the largest
// image height y / z of a point of the sphere's great circle through the axis,
// (r sin phi) / (d + r cos phi), searched over phi, as a share of the image's half
// height tan_half_vertical.
inline double projected_height_share(double r, double d, double tan_half_vertical) {
  auto image_y = [&](double phi) { return r * std::sin(phi) / (d + r * std::cos(phi)); };
  double lo = 0, hi = 3.14159265358979323846;  // image_y is unimodal on [0, pi]
  for (int i = 0; i < 200; ++i) {
    const double m1 = lo + (hi - lo) / 3, m2 = hi - (hi - lo) / 3;
    if (image_y(m1) < image_y(m2)) {
      lo = m1;
    } else {
      hi = m2;
    }
  }
  return image_y((lo + hi) / 2) / tan_half_vertical;
}

}  // namespace keyframe::test
