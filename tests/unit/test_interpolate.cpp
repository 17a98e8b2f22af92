// slerp and the Interpolator, checked by the properties that define them.
#include "keyframe/interpolate.hpp"
#include "test_support.hpp"

namespace keyframe {
namespace {

using test::kAngleTolerance;
using test::kUnitTolerance;
using test::rotation_angle_between;
using test::same_rotation;

Quat about(Vec3 axis, double degrees) {
  return quat_from_axis_angle(axis * (1 / length(axis)), degrees_to_radians(degrees));
}

TEST(Slerp, EndsAreTheKeys) {
  test::Random random;
  for (int i = 0; i < 200; ++i) {
    const Quat a = random.rotation(), b = random.rotation();
    EXPECT_TRUE(same_rotation(slerp_shortest(a, b, 0), a));
    EXPECT_TRUE(same_rotation(slerp_shortest(a, b, 1), b));
    EXPECT_TRUE(same_rotation(slerp(a, b, 0), a));
    EXPECT_TRUE(same_rotation(slerp(a, b, 1), b));
  }
}

// The assignment's remark: slerp(q1, q2, 1/2) is q1 + q2, normalised.
TEST(Slerp, MidpointIsTheNormalisedSum) {
  test::Random random;
  for (int i = 0; i < 200; ++i) {
    const Quat a = random.rotation();
    Quat b = random.rotation();
    if (dot(a, b) < 0) b = -b;
    EXPECT_TRUE(same_rotation(slerp_shortest(a, b, 0.5), normalized(a + b)));
  }
}

TEST(Slerp, TurnsAtConstantAngularSpeed) {
  test::Random random;
  for (int i = 0; i < 100; ++i) {
    const Quat a = random.rotation(), b = random.rotation();
    const double total = rotation_angle_between(a, b);
    for (double u : {0.1, 0.25, 0.5, 0.8}) {
      const Quat q = slerp_shortest(a, b, u);
      EXPECT_NEAR(rotation_angle_between(a, q), u * total, kAngleTolerance);
      EXPECT_NEAR(rotation_angle_between(q, b), (1 - u) * total, kAngleTolerance);
    }
  }
}

TEST(Slerp, StaysAboutTheCommonAxis) {
  const Quat q = slerp_shortest(about({0, 1, 0}, 10), about({0, 1, 0}, 70), 0.5);
  EXPECT_TRUE(same_rotation(q, about({0, 1, 0}, 40)));
}

// 350 degrees about y is -10: the short way from 0 goes through -5, not 175.
TEST(Slerp, TakesTheShortestArc) {
  const Quat a = about({0, 1, 0}, 0), b = about({0, 1, 0}, 350);
  ASSERT_LT(dot(a, b), 0);  // the case that needs the sign flip
  EXPECT_TRUE(same_rotation(slerp_shortest(a, b, 0.5), about({0, 1, 0}, -5)));
  EXPECT_TRUE(same_rotation(slerp_shortest(a, -b, 0.5), about({0, 1, 0}, -5)));
  // The plain formula goes the long way round.
  EXPECT_TRUE(same_rotation(slerp(a, b, 0.5), about({0, 1, 0}, 175)));
}

TEST(Slerp, NearlyParallelKeysStayFiniteAndBetween) {
  const Quat a = about({1, 2, 3}, 40), b = about({1, 2, 3}, 40 + 1e-9);
  for (double u : {0.0, 1e-3, 0.5, 0.999, 1.0}) {
    const Quat q = slerp_shortest(a, b, u);
    EXPECT_TRUE(std::isfinite(q.w) && std::isfinite(q.x) && std::isfinite(q.y) &&
                std::isfinite(q.z));
    EXPECT_NEAR(length(q), 1, kUnitTolerance);
    EXPECT_TRUE(same_rotation(q, about({1, 2, 3}, 40 + u * 1e-9)));
  }
  // Identical keys.
  EXPECT_TRUE(same_rotation(slerp_shortest(a, a, 0.3), a));
}

// q and -q are the same rotation: the shortest arc between them is no motion at all.
TEST(Slerp, AntipodalQuaternionsMeanNoMotion) {
  const Quat a = about({0, 0, 1}, 30);
  for (double u : {0.0, 0.3, 0.5, 1.0}) EXPECT_TRUE(same_rotation(slerp_shortest(a, -a, u), a));
}

TEST(Slerp, PlainFormulaIsDeterministicAndUnitAtAntipodes) {
  const Quat a = about({0, 0, 1}, 30);
  const Quat mid = slerp(a, -a, 0.5);
  EXPECT_NEAR(length(mid), 1, kUnitTolerance);
  EXPECT_NEAR(dot(mid, a), 0, kUnitTolerance);  // a quarter of the way round the 4D circle
  EXPECT_TRUE(same_rotation(slerp(a, -a, 1), -a));
}

TEST(Slerp, OutputIsUnit) {
  test::Random random;
  for (int i = 0; i < 1000; ++i) {
    const Quat q = slerp_shortest(random.rotation(), random.rotation(), random.uniform(0, 1));
    EXPECT_NEAR(length(q), 1, kUnitTolerance);
  }
}

TEST(Lerp, PassesExactlyThroughBothEnds) {
  const Vec3 a{0.1, -0.7, 3}, b{1e6, 0.3, -0.1};
  const Vec3 at0 = lerp(a, b, 0), at1 = lerp(a, b, 1);
  EXPECT_EQ(at0.x, a.x);
  EXPECT_EQ(at0.y, a.y);
  EXPECT_EQ(at1.x, b.x);
  EXPECT_EQ(at1.y, b.y);
  EXPECT_EQ(at1.z, b.z);
  const Vec3 mid = lerp(a, b, 0.25);
  EXPECT_DOUBLE_EQ(mid.y, -0.7 + 0.25 * 1.0);
}

}  // namespace
}  // namespace keyframe
