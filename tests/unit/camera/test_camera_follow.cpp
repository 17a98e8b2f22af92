// The `frame` camera's path: smoother than the object's, within its bounds.
#include <cmath>

#include "keyframe/camera/camera_follow.hpp"
#include "keyframe/motion/sampler.hpp"
#include "track_support.hpp"

namespace keyframe {
namespace {

using test::near_vec;
using test::track_from;

const Vec3 kDirection{0.6, 0, -0.8};  // unit
constexpr double kDistance = 7;

double angle_between(Vec3 a, Vec3 b) { return std::atan2(length(cross(a, b)), dot(a, b)); }

const char* const kZigzag =
    "0, -3,0,0, 0,1,0,0\n1, -1.5,0,1.5, 0,1,0,0\n2, 0,0,0, 0,1,0,0\n3, 1.5,0,1.5, 0,1,0,0\n"
    "4, 3,0,0, 0,1,0,0\n";

TEST(FollowPlan, SmoothsTheCornersOfALinearZigzag) {
  const Track track = track_from(kZigzag);
  const Interpolator interpolator(track, {});
  const FollowPlan plan(interpolator, kDistance, kDirection, 0.5);
  EXPECT_EQ(plan.strength(), 1);
  Sampler sampler(interpolator);
  auto camera = [&](double t) { return plan.location(t, sampler.position(t)); };
  double object = 0, smoothed = 0;
  const double h = 1.0 / 30;
  for (int i = 1; i < 120; ++i) {
    const double t = i * h;
    object = std::fmax(object, length(sampler.position(t + h) - sampler.position(t) * 2 +
                                      sampler.position(t - h)));
    smoothed = std::fmax(smoothed, length(camera(t + h) - camera(t) * 2 + camera(t - h)));
  }
  EXPECT_GT(object, 0.09);  // the corners: a velocity change of 3 units/s, at 30 fps
  EXPECT_LT(smoothed, 0.5 * object);
}

TEST(FollowPlan, StartsAndEndsRigidlyAttached) {
  const Track track = track_from(kZigzag);
  const Interpolator interpolator(track, {});
  const FollowPlan plan(interpolator, kDistance, kDirection, 0.5);
  EXPECT_TRUE(
      near_vec(plan.location(0, {-3, 0, 0}), Vec3{-3, 0, 0} + kDirection * kDistance, 1e-9));
  EXPECT_TRUE(near_vec(plan.location(4, {3, 0, 0}), Vec3{3, 0, 0} + kDirection * kDistance, 1e-9));
}

TEST(FollowPlan, NoSmoothingIsRigid) {
  const Track track = track_from(kZigzag);
  const Interpolator interpolator(track, {});
  const FollowPlan plan(interpolator, kDistance, kDirection, 0);
  EXPECT_EQ(plan.strength(), 0);
  EXPECT_TRUE(near_vec(plan.location(1.3, {1, 2, 3}), Vec3{1, 2, 3} + kDirection * kDistance, 0));
}

std::string fast_zigzag(double scale) {
  std::string text;
  for (int k = 0; k <= 6; ++k) {
    char line[200];
    std::snprintf(line, sizeof line, "%d, %.17g,%.17g,%.17g, 0,1,0,0\n", k, scale * k,
                  scale * (k % 2), scale * ((k * 7) % 3));
    text += line;
  }
  return text;
}

// A path far faster than its object is large: the strength drops so that the camera
// stays near its rigid place and the view turns slowly, at every scale. With a long
// smoothing the reach bound decides; with a short one, the turn bound.
TEST(FollowPlan, KeepsItsBoundsOnFastPaths) {
  for (double scale : {1.0, 10.0, 100.0, 1e5}) {
    for (double sigma : {0.05, 0.1, 0.5}) {
      const Track track = track_from(fast_zigzag(scale));
      const Interpolator interpolator(track, {});
      const FollowPlan plan(interpolator, kDistance, kDirection, sigma);
      if (scale >= 100) {
        EXPECT_LT(plan.strength(), 1) << scale;
      }
      Sampler sampler(interpolator);
      const double h = 1.0 / 240;
      Vec3 previous_view;
      double largest_reach = 0, fastest_turn = 0;
      for (int i = 0; i <= 6 * 240; ++i) {
        const double t = i * h;
        const Vec3 p = sampler.position(t);
        const Vec3 c = plan.location(t, p);
        largest_reach = std::fmax(largest_reach, length(c - (p + kDirection * kDistance)));
        const Vec3 view = p - c;
        if (i > 0) fastest_turn = std::fmax(fastest_turn, angle_between(view, previous_view) / h);
        previous_view = view;
      }
      // The bounds hold on the planning grid; between its points, within a few percent.
      EXPECT_LE(largest_reach, kFollowReach * kDistance * 1.05) << scale << " " << sigma;
      EXPECT_LE(fastest_turn, kFollowTurnRate * 1.05) << scale << " " << sigma;
    }
  }
}

// The strength is the largest the two bounds allow, as camera_follow.hpp writes them.
TEST(FollowPlan, StrengthIsTheLargestBothBoundsAllow) {
  for (double scale : {1.0, 10.0, 1e3}) {
    for (double sigma : {0.05, 0.5}) {
      const Track track = track_from(fast_zigzag(scale));
      const Interpolator interpolator(track, {});
      const FollowPlan plan(interpolator, kDistance, kDirection, sigma);
      const SmoothedPath s(interpolator, sigma);
      const double reach_bound = 0.25 * kDistance / s.largest_offset();
      const double turn_bound =
          degrees_to_radians(60) * (1 - 0.25) * kDistance / s.largest_offset_rate();
      EXPECT_DOUBLE_EQ(plan.strength(), std::fmin(1.0, std::fmin(reach_bound, turn_bound)))
          << scale << " " << sigma;
    }
  }
  // Both bounds decide somewhere in that range.
  const Track slow = track_from(fast_zigzag(10));
  const Interpolator interpolator(slow, {});
  const SmoothedPath s(interpolator, 0.05);
  EXPECT_LT(degrees_to_radians(60) * 0.75 * kDistance / s.largest_offset_rate(),
            0.25 * kDistance / s.largest_offset());
}

}  // namespace
}  // namespace keyframe
