// The smoothed path against a brute-force convolution, and its promises: lines kept,
// ends kept, corners rounded by the Gaussian's own amount.
#include <cmath>
#include <functional>

#include "keyframe/camera/path_smoothing.hpp"
#include "keyframe/motion/sampler.hpp"
#include "track_support.hpp"

namespace keyframe {
namespace {

using test::near_vec;
using test::track_from;

// A ramp with one corner, of velocity change dv, smoothed by a Gaussian of sigma:
// s - p at the corner is dv sigma / sqrt(2 pi) (the Gaussian's mean distance from a
// point, half of it).
double corner_offset(double dv, double sigma) { return dv * sigma / std::sqrt(2 * kPi); }

// The continued path written out as the definition says, recursively.
Vec3 continued(Sampler& sampler, double a, double b, double t) {
  if (t < a) return sampler.position(a) * 2 - continued(sampler, a, b, 2 * a - t);
  if (t > b) return sampler.position(b) * 2 - continued(sampler, a, b, 2 * b - t);
  return sampler.position(t);
}

// The convolution by a fine midpoint rule over +-4 sigma.
Vec3 brute_force(const Interpolator& interpolator, double sigma, double t) {
  Sampler sampler(interpolator);
  const double a = interpolator.track().start_time(), b = interpolator.track().end_time();
  const int n = 8000;
  Vec3 sum;
  double total = 0;
  for (int i = 0; i < n; ++i) {
    const double tau = -4 * sigma + 8 * sigma * (i + 0.5) / n;
    const double w = std::exp(-0.5 * tau * tau / (sigma * sigma));
    sum = sum + continued(sampler, a, b, t + tau) * w;
    total += w;
  }
  return sum * (1 / total);
}

TEST(PathSmoothing, KeepsAStraightLineAtConstantSpeed) {
  const Track track = track_from("0, 1,2,3, 0,1,0,0\n2, 5,0,3, 0,1,0,0\n5, 11,-3,3, 0,1,0,0\n");
  const Interpolator interpolator(track, {});
  Sampler sampler(interpolator);
  for (double sigma : {0.05, 0.5, 3.0, 100.0}) {
    const SmoothedPath s(interpolator, sigma);
    for (double t = 0; t <= 5; t += 0.0625) {
      EXPECT_TRUE(near_vec(s.position(t), sampler.position(t), 1e-9)) << sigma << " " << t;
      EXPECT_TRUE(near_vec(s.velocity(t), {2, -1, 0}, 1e-8)) << sigma << " " << t;
    }
    EXPECT_LT(s.largest_offset(), 1e-9);
  }
}

TEST(PathSmoothing, PassesThroughBothEnds) {
  const Track track = track_from(
      "0, -3,0,0, 0,1,0,0\n1, -1.5,0,1.5, 0,1,0,0\n2, 0,0,0, 0,1,0,0\n3, 1.5,2,1.5, 0,1,0,0\n");
  const Interpolator interpolator(track, {});
  for (double sigma : {0.1, 0.5, 2.0, 50.0}) {
    const SmoothedPath s(interpolator, sigma);
    EXPECT_TRUE(near_vec(s.position(0), {-3, 0, 0}, 1e-9)) << sigma;
    EXPECT_TRUE(near_vec(s.position(3), {1.5, 2, 1.5}, 1e-9)) << sigma;
    // Held outside the clip.
    EXPECT_TRUE(near_vec(s.position(-1), s.position(0), 0)) << sigma;
    EXPECT_TRUE(near_vec(s.position(4), s.position(3), 0)) << sigma;
  }
}

TEST(PathSmoothing, RoundsACornerByTheGaussiansAmount) {
  // A long straight run each side, so the ends are far from the corner.
  const Track track = track_from("0, 0,0,0, 0,1,0,0\n10, 10,0,0, 0,1,0,0\n20, 10,0,10, 0,1,0,0\n");
  const Interpolator interpolator(track, {});
  const double sigma = 0.5;
  const SmoothedPath s(interpolator, sigma);
  const double dv = std::sqrt(2.0);  // (1, 0, 0) -> (0, 0, 1)
  EXPECT_NEAR(s.largest_offset(), corner_offset(dv, sigma), 0.01 * corner_offset(dv, sigma));
  // The offset changes at most at half the velocity change (at the corner itself).
  EXPECT_NEAR(s.largest_offset_rate(), dv / 2, 0.05 * dv / 2);
  // Second differences at 30 fps: the object's one frame spike is spread out.
  Sampler sampler(interpolator);
  double object = 0, smoothed = 0;
  const double h = 1.0 / 30;
  for (double t = 8; t <= 12; t += h) {
    object = std::fmax(object, length(sampler.position(t + h) - sampler.position(t) * 2 +
                                      sampler.position(t - h)));
    smoothed =
        std::fmax(smoothed, length(s.position(t + h) - s.position(t) * 2 + s.position(t - h)));
  }
  EXPECT_LT(smoothed, 0.1 * object);
}

TEST(PathSmoothing, MatchesABruteForceConvolution) {
  test::Random random;
  for (int n = 0; n < 8; ++n) {
    std::string text;
    double t = 0;
    for (int k = 0; k < 6; ++k) {
      char line[200];
      std::snprintf(line, sizeof line, "%.17g, %.17g,%.17g,%.17g, 0,1,0,0\n", t,
                    random.uniform(-5, 5), random.uniform(-5, 5), random.uniform(-5, 5));
      text += line;
      t += random.uniform(0.2, 2);
    }
    const Track track = track_from(text);
    for (TranslationMode mode : {TranslationMode::linear, TranslationMode::catmull_rom}) {
      InterpolationOptions options;
      options.translation = mode;
      const Interpolator interpolator(track, options);
      const double sigma = random.uniform(0.1, 1.5);
      const SmoothedPath s(interpolator, sigma);
      // Both sum the same continued path; they differ by the grid's quadrature of the
      // corners, under a hundredth of the rounding a corner gets.
      const double tolerance = 0.01 * corner_offset(20, sigma);
      for (int i = 0; i <= 40; ++i) {
        const double at = track.end_time() * i / 40;
        EXPECT_TRUE(near_vec(s.position(at), brute_force(interpolator, sigma, at), tolerance))
            << "track " << n << " t " << at << " sigma " << sigma;
      }
    }
  }
}

TEST(PathSmoothing, VelocityIsTheDerivativeOfPosition) {
  const Track track = track_from("0, 0,0,0, 0,1,0,0\n1, 2,1,0, 0,1,0,0\n2.5, 2,3,4, 0,1,0,0\n");
  const Interpolator interpolator(track, {});
  const SmoothedPath s(interpolator, 0.3);
  const double h = 1e-6;
  for (double t = 0.1; t < 2.4; t += 0.13) {
    const Vec3 difference = (s.position(t + h) - s.position(t - h)) * (1 / (2 * h));
    EXPECT_TRUE(near_vec(s.velocity(t), difference, 1e-5)) << t;
  }
}

TEST(PathSmoothing, AStillObjectStaysStill) {
  const Track track = track_from("0, 1,1,1, 0,1,0,0\n3, 1,1,1, 1,0,0,90\n");
  const Interpolator interpolator(track, {});
  const SmoothedPath s(interpolator, 0.5);
  for (double t = 0; t <= 3; t += 0.1) EXPECT_TRUE(near_vec(s.position(t), {1, 1, 1}, 1e-12));
  EXPECT_LT(s.largest_offset(), 1e-12);
}

// A kernel far longer than the clip: the continuation is the line through both ends
// plus an odd periodic part whose mean is 0, so the camera goes straight.
TEST(PathSmoothing, AVeryLongSmoothingGoesStraightFromEndToEnd) {
  const Track track = track_from("0, 0,0,0, 0,1,0,0\n0.5, 0,3,0, 0,1,0,0\n1, 2,0,0, 0,1,0,0\n");
  const Interpolator interpolator(track, {});
  const SmoothedPath s(interpolator, 1000);
  for (double t = 0; t <= 1; t += 0.125) {
    EXPECT_TRUE(near_vec(s.position(t), {2 * t, 0, 0}, 1e-3)) << t;
  }
}

TEST(PathSmoothing, AClipShorterThanTheKernelKeepsItsEnds) {
  const Track track = track_from("0, 0,0,0, 0,1,0,0\n0.05, 1,1,0, 0,1,0,0\n0.1, 2,0,0, 0,1,0,0\n");
  const Interpolator interpolator(track, {});
  const SmoothedPath s(interpolator, 0.5);
  EXPECT_TRUE(near_vec(s.position(0), {0, 0, 0}, 1e-9));
  EXPECT_TRUE(near_vec(s.position(0.1), {2, 0, 0}, 1e-9));
}

// However short the clip, the kernel stays small and the path finite: the line
// between the ends (a clip of 1.1e-310 s once asked for a kernel of 1e310 points).
TEST(PathSmoothing, AVeryShortClipGoesStraightWithASmallKernel) {
  for (double duration : {1e-3, 1e-9, 1.1e-310}) {
    char text[200];
    std::snprintf(text, sizeof text, "0, 0,0,0, 0,1,0,0\n%.17g, 1,2,0, 0,1,0,0\n", duration);
    const Track track = track_from(text);
    const Interpolator interpolator(track, {});
    const SmoothedPath s(interpolator, 0.5);
    EXPECT_LE(s.sigma() / s.grid_step(), 16.0 * (1 + 1e-12)) << duration;
    EXPECT_TRUE(near_vec(s.position(duration / 2), {0.5, 1, 0}, 1e-9)) << duration;
    EXPECT_TRUE(near_vec(s.position(duration), {1, 2, 0}, 1e-9)) << duration;
  }
}

TEST(PathSmoothing, ALongClipGetsACoarserGrid) {
  const Track track = track_from("0, 0,0,0, 0,1,0,0\n100000, 1,0,0, 0,1,0,0\n");
  const Interpolator interpolator(track, {});
  const SmoothedPath s(interpolator, 0.01);
  EXPECT_LE(100000 / s.grid_step(), static_cast<double>(kMaxSmoothingGridPoints) * (1 + 1e-12));
  EXPECT_GE(s.sigma(), 8 * s.grid_step() * (1 - 1e-12));
}

}  // namespace
}  // namespace keyframe
