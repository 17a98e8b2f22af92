// Lens arithmetic against a brute-force projection of the sphere.
#include <cmath>

#include "keyframe/camera/framing.hpp"
#include "test_support.hpp"

namespace keyframe {
namespace {

// Shares of the image height: the brute-force search converges far below this.
constexpr double kShareTolerance = 1e-9;

TEST(Framing, SphereShareMatchesTheProjectedSilhouette) {
  test::Random random;
  for (int n = 0; n < 200; ++n) {
    const double r = std::pow(10.0, random.uniform(-4, 5));
    const double d = r * (1 + std::pow(10.0, random.uniform(-3, 3)));
    const double v = degrees_to_radians(random.uniform(1, 170));
    EXPECT_NEAR(sphere_height_fraction(r, d, v),
                test::projected_height_share(r, d, std::tan(v / 2)),
                kShareTolerance * std::fmax(1, sphere_height_fraction(r, d, v)))
        << "r " << r << " d " << d << " v " << v;
  }
}

TEST(Framing, TheLensForAFramingGivesThatFraming) {
  test::Random random;
  for (int n = 0; n < 200; ++n) {
    const double r = std::pow(10.0, random.uniform(-4, 5));
    const double d = r * (1 + std::pow(10.0, random.uniform(-2, 4)));
    const double f = random.uniform(0.01, 0.99);
    const double v = vertical_fov_for_framing(r, d, f);
    EXPECT_GT(v, 0);
    EXPECT_LT(v, kPi);
    EXPECT_NEAR(test::projected_height_share(r, d, std::tan(v / 2)), f, kShareTolerance);
  }
}

TEST(Framing, TheDistanceForAFramingGivesThatFraming) {
  for (double f : {0.05, 0.4, 0.9}) {
    for (double v_degrees : {10.0, 40.0, 90.0}) {
      const double v = degrees_to_radians(v_degrees);
      const double d = distance_for_framing(2.5, v, f);
      EXPECT_NEAR(test::projected_height_share(2.5, d, std::tan(v / 2)), f, kShareTolerance);
    }
  }
}

// The reason for the exact formula: the small-angle one misses by 1 % at the
// default framing and by 5 % at 0.9.
TEST(Framing, TheSmallAngleApproximationWouldBeWrong) {
  const double v = degrees_to_radians(40);
  for (const auto& [f, short_by] : {std::pair{0.4, 0.01}, std::pair{0.9, 0.049}}) {
    const double d = distance_for_framing(1, v, f);
    const double small_angle = 1 / (d * std::tan(v / 2));
    EXPECT_LT(small_angle, f * (1 - short_by)) << f;
  }
}

// POV-Ray: `right x * A`, `up y` and `angle h` make the direction vector
// 0.5 A / tan(h / 2) long, so the vertical half angle has tangent 0.5 / that.
TEST(Framing, HorizontalAngleIsPovRaysAngle) {
  for (double aspect : {4.0 / 3.0, 16.0 / 9.0, 0.5, 1.0}) {
    for (double v_degrees : {5.0, 40.0, 120.0}) {
      const double h = horizontal_fov(degrees_to_radians(v_degrees), aspect);
      const double direction_length = 0.5 * aspect / std::tan(h / 2);
      EXPECT_NEAR(2 * std::atan(0.5 / direction_length), degrees_to_radians(v_degrees), 1e-12);
      EXPECT_NEAR(vertical_fov(h, aspect), degrees_to_radians(v_degrees), 1e-12);
    }
  }
}

TEST(Framing, TallImagesFrameByTheirWidth) {
  EXPECT_DOUBLE_EQ(height_fraction(0.4, 4.0 / 3.0), 0.4);
  EXPECT_DOUBLE_EQ(height_fraction(0.4, 1.0), 0.4);
  EXPECT_DOUBLE_EQ(height_fraction(0.8, 0.5), 0.4);  // 0.8 of the width is 0.4 of the height
}

}  // namespace
}  // namespace keyframe
