// Axis/angle -> quaternion -> matrix, checked against Rodrigues' formula (written
// here independently) and against POV-Ray's own rotation sense.
#include "keyframe/base/math.hpp"
#include "test_support.hpp"

namespace keyframe {
namespace {

using test::kUnitTolerance;
using test::near_vec;
using test::same_rotation;

// Rodrigues: v cos a + (k x v) sin a + k (k.v)(1 - cos a), for unit k.
Vec3 rodrigues(Vec3 k, double a, Vec3 v) {
  return v * std::cos(a) + cross(k, v) * std::sin(a) + k * (dot(k, v) * (1 - std::cos(a)));
}

TEST(AxisAngle, QuarterTurnAboutY) {
  const Quat q = quat_from_axis_angle({0, 1, 0}, kPi / 2);
  EXPECT_NEAR(q.w, std::sqrt(0.5), kUnitTolerance);
  EXPECT_NEAR(q.x, 0, kUnitTolerance);
  EXPECT_NEAR(q.y, std::sqrt(0.5), kUnitTolerance);
  EXPECT_NEAR(q.z, 0, kUnitTolerance);
}

TEST(AxisAngle, ZeroAngleIsIdentity) {
  const Quat q = quat_from_axis_angle({0.6, 0, 0.8}, 0);
  EXPECT_EQ(q.w, 1);
  EXPECT_EQ(q.x, 0);
  EXPECT_EQ(q.y, 0);
  EXPECT_EQ(q.z, 0);
}

TEST(AxisAngle, FullTurnIsTheSameRotationWithTheOtherSign) {
  const Quat q = quat_from_axis_angle({0, 0, 1}, 2 * kPi);
  EXPECT_NEAR(q.w, -1, kUnitTolerance);
  EXPECT_TRUE(same_rotation(q, Quat{}));
}

TEST(AxisAngle, IsUnitForAnyAxisAndAngle) {
  test::Random random;
  for (int i = 0; i < 1000; ++i) {
    const Quat q = quat_from_axis_angle(random.unit_vector(), random.uniform(-100, 100));
    EXPECT_NEAR(length(q), 1, kUnitTolerance);
  }
}

// POV-Ray: vaxis_rotate(x, y, 90) is <0, 0, -1> and rotate y*90 takes x there too.
TEST(RotationMatrix, FollowsPovRaysRotationSense) {
  const Mat3 about_y = rotation_matrix(quat_from_axis_angle({0, 1, 0}, kPi / 2));
  EXPECT_TRUE(near_vec(about_y * Vec3{1, 0, 0}, {0, 0, -1}, kUnitTolerance));
  EXPECT_TRUE(near_vec(about_y * Vec3{0, 0, 1}, {1, 0, 0}, kUnitTolerance));
  const Mat3 about_x = rotation_matrix(quat_from_axis_angle({1, 0, 0}, kPi / 2));
  EXPECT_TRUE(near_vec(about_x * Vec3{0, 1, 0}, {0, 0, 1}, kUnitTolerance));
  const Mat3 about_z = rotation_matrix(quat_from_axis_angle({0, 0, 1}, kPi / 2));
  EXPECT_TRUE(near_vec(about_z * Vec3{1, 0, 0}, {0, 1, 0}, kUnitTolerance));
}

TEST(RotationMatrix, MatchesRodriguesFormula) {
  test::Random random;
  for (int i = 0; i < 500; ++i) {
    const Vec3 axis = random.unit_vector();
    const double angle = random.uniform(-2 * kPi, 2 * kPi);
    const Mat3 m = rotation_matrix(quat_from_axis_angle(axis, angle));
    for (Vec3 v : {Vec3{1, 0, 0}, Vec3{0, 1, 0}, Vec3{0, 0, 1}, Vec3{0.3, -2, 5}}) {
      EXPECT_TRUE(near_vec(m * v, rodrigues(axis, angle, v), 8 * kUnitTolerance));
    }
  }
}

TEST(RotationMatrix, IsOrthonormalWithDeterminantOne) {
  test::Random random;
  for (int i = 0; i < 500; ++i) {
    const Mat3 m = rotation_matrix(random.rotation());
    const Vec3 a = m.column(0), b = m.column(1), c = m.column(2);
    EXPECT_NEAR(dot(a, a), 1, kUnitTolerance);
    EXPECT_NEAR(dot(b, b), 1, kUnitTolerance);
    EXPECT_NEAR(dot(c, c), 1, kUnitTolerance);
    EXPECT_NEAR(dot(a, b), 0, kUnitTolerance);
    EXPECT_NEAR(dot(a, c), 0, kUnitTolerance);
    EXPECT_NEAR(dot(b, c), 0, kUnitTolerance);
    EXPECT_NEAR(dot(cross(a, b), c), 1, kUnitTolerance);
  }
}

TEST(RotationMatrix, IsTheSameForQAndMinusQ) {
  test::Random random;
  for (int i = 0; i < 100; ++i) {
    const Quat q = random.rotation();
    const Mat3 a = rotation_matrix(q), b = rotation_matrix(-q);
    for (int r = 0; r < 3; ++r) {
      for (int c = 0; c < 3; ++c) EXPECT_NEAR(a.m[r][c], b.m[r][c], kUnitTolerance);
    }
  }
}

TEST(RotationMatrix, AgreesWithQuaternionSandwich) {
  test::Random random;
  for (int i = 0; i < 200; ++i) {
    const Quat q = random.rotation();
    const Vec3 v{random.uniform(-3, 3), random.uniform(-3, 3), random.uniform(-3, 3)};
    EXPECT_TRUE(near_vec(rotation_matrix(q) * v, rotate(q, v), 16 * kUnitTolerance));
  }
}

TEST(QuaternionProduct, ComposesRotationsRightToLeft) {
  const Quat about_x = quat_from_axis_angle({1, 0, 0}, kPi / 2);
  const Quat about_y = quat_from_axis_angle({0, 1, 0}, kPi / 2);
  // x first: y -> z; then about y: z -> x.
  EXPECT_TRUE(near_vec(rotate(about_y * about_x, {0, 1, 0}), {1, 0, 0}, kUnitTolerance));
}

// Shepperd's branches all taken: a half turn (w = 0) and random rotations.
TEST(Quaternion, FromRotationMatrixRoundTrips) {
  test::Random random;
  for (int i = 0; i < 2000; ++i) {
    const Quat q = i == 0 ? quat_from_axis_angle({0, 1, 0}, kPi) : random.rotation();
    const Quat back = quat_from_rotation(rotation_matrix(q));
    EXPECT_TRUE(same_rotation(back, q, 1e-12));
    EXPECT_GE(back.w, 0);
  }
}

}  // namespace
}  // namespace keyframe
