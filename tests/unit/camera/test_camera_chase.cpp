// The `chase` camera: behind the motion, turning at a bounded rate, holding still.
#include <cmath>

#include "keyframe/camera/camera_chase.hpp"
#include "keyframe/motion/sampler.hpp"
#include "track_support.hpp"

namespace keyframe {
namespace {

using test::track_from;

constexpr double kDistance = 7;
constexpr double kFps = 30;

// The horizontal direction from the camera to the object, as an angle.
double view_heading(const ChasePlan& plan, double t, Vec3 p) {
  const Vec3 view = p - plan.location(t, p);
  return std::atan2(view.z, view.x);
}

double wrapped(double a) { return std::remainder(a, 2 * kPi); }

TEST(ChasePlan, StaysBehindAndAboveAStraightFlight) {
  const Track track = track_from("0, 0,1,0, 0,1,0,0\n4, 8,1,8, 0,1,0,0\n");
  const Interpolator interpolator(track, {});
  const ChasePlan plan(interpolator, kDistance, 0.5, 1 / kFps);
  Sampler sampler(interpolator);
  for (double t = 0; t <= 4; t += 0.25) {
    const Vec3 p = sampler.position(t);
    const Vec3 c = plan.location(t, p);
    EXPECT_NEAR(length(c - p), kDistance, 1e-12);
    EXPECT_NEAR(wrapped(view_heading(plan, t, p) - kPi / 4), 0, 1e-9) << t;  // along (1, 0, 1)
    EXPECT_NEAR(std::asin((c.y - p.y) / kDistance), kChaseElevation, 1e-12);
  }
}

TEST(ChasePlan, WithNoMotionLooksAlongPlusZ) {
  const Track track = track_from("0, 1,2,3, 0,1,0,0\n2, 1,2,3, 0,1,0,90\n");
  const Interpolator interpolator(track, {});
  const ChasePlan plan(interpolator, kDistance, 0.5, 1 / kFps);
  EXPECT_NEAR(plan.heading(1), kPi / 2, 1e-12);
  const ChasePlan still(interpolator, kDistance, 0.5, 1 / kFps);
  EXPECT_NEAR(still.heading(0), kPi / 2, 1e-12);
}

TEST(ChasePlan, HoldsItsHeadingWhileTheObjectStandsOrClimbsStraight) {
  // East, stop, straight up, then north.
  const Track track = track_from(
      "0, 0,0,0, 0,1,0,0\n2, 6,0,0, 0,1,0,0\n4, 6,0,0, 0,1,0,0\n6, 6,6,0, 0,1,0,0\n"
      "8, 6,6,6, 0,1,0,0\n");
  const Interpolator interpolator(track, {});
  const ChasePlan plan(interpolator, kDistance, 0.25, 1 / kFps);
  // (The turn north starts about 1.1 s early: the plan anticipates it.)
  for (double t : {0.5, 1.5, 3.0, 4.2}) EXPECT_NEAR(wrapped(plan.heading(t)), 0, 1e-6) << t;
  EXPECT_NEAR(wrapped(plan.heading(7.9) - kPi / 2), 0, 1e-6);
}

TEST(ChasePlan, BeforeAnyMotionTakesTheFirstHeading) {
  const Track track = track_from("0, 0,0,0, 0,1,0,0\n3, 0,0,0, 0,1,0,0\n5, 0,0,-4, 0,1,0,0\n");
  const Interpolator interpolator(track, {});
  const ChasePlan plan(interpolator, kDistance, 0.25, 1 / kFps);
  EXPECT_NEAR(wrapped(plan.heading(0) + kPi / 2), 0, 1e-6);  // along -z
}

// A reversal along one line asks for a half turn at once; a U-turn on a tight curve
// for 180 degrees a second: both turn at most kChaseTurnRate.
TEST(ChasePlan, NeverWhipsRound) {
  std::string uturn = "0, 0,0,0, 0,1,0,0\n2, 8,0,0, 0,1,0,0\n";
  for (int k = 1; k <= 6; ++k) {
    char line[200];
    const double a = -kPi / 2 + kPi * k / 6;
    std::snprintf(line, sizeof line, "%.17g, %.17g,0,%.17g, 0,1,0,0\n", 2 + k / 6.0,
                  8 + 1.5 * std::cos(a), 1.5 + 1.5 * std::sin(a));
    uturn += line;
  }
  uturn += "6, 0,0,3, 0,1,0,0\n";
  for (const std::string& text :
       {std::string("0, 0,0,0, 0,1,0,0\n3, 8,0,0, 0,1,0,0\n6, 0,0,0, 0,1,0,0\n"), uturn}) {
    const Track track = track_from(text);
    InterpolationOptions options;
    options.translation = TranslationMode::catmull_rom;
    const Interpolator interpolator(track, options);
    const ChasePlan plan(interpolator, kDistance, 0.5, 1 / kFps);
    const double h = 1 / 600.0;
    double fastest = 0;
    for (double t = 0; t + h <= track.end_time(); t += h) {
      fastest = std::fmax(fastest, std::fabs(plan.heading(t + h) - plan.heading(t)) / h);
    }
    EXPECT_LE(fastest, kChaseTurnRate * (1 + 1e-9)) << text;
    EXPECT_GT(fastest, 0.5 * kChaseTurnRate) << text;  // it did turn round
    // Round by a half turn, the way the object went (to within the Catmull-Rom ends).
    EXPECT_NEAR(std::fabs(plan.heading(track.end_time()) - plan.heading(0)), kPi, 0.01) << text;
  }
}

// Limited forwards and backwards and averaged: the turn at a corner is centred on it,
// begun as early as it is finished late.
TEST(ChasePlan, TurnsSymmetricallyAboutACorner) {
  // East for 4 s, then north for 4 s: a right-angle corner at t = 4.
  const Track track = track_from("0, 0,0,0, 0,1,0,0\n4, 8,0,0, 0,1,0,0\n8, 8,0,8, 0,1,0,0\n");
  const Interpolator interpolator(track, {});
  const ChasePlan plan(interpolator, kDistance, 0.25, 1 / kFps);
  EXPECT_NEAR(plan.heading(4), kPi / 4, 1e-6);
  for (double x : {0.1, 0.3, 0.5, 0.8}) {
    EXPECT_NEAR(plan.heading(4 - x) - 0, kPi / 2 - plan.heading(4 + x), 1e-6) << x;
  }
}

// Round and round, both ways: the heading passes +-180 degrees without a jump.
TEST(ChasePlan, CirclesBothWaysWithoutAJump) {
  for (double sense : {1.0, -1.0}) {
    std::string text;
    for (int k = 0; k <= 48; ++k) {
      char line[200];
      const double a = sense * 2 * kPi * k / 24;  // two turns, 60 degrees a second
      std::snprintf(line, sizeof line, "%.17g, %.17g,0,%.17g, 0,1,0,0\n", k * 0.25,
                    10 * std::cos(a), 10 * std::sin(a));
      text += line;
    }
    const Track track = track_from(text);
    InterpolationOptions options;
    options.translation = TranslationMode::catmull_rom;
    const Interpolator interpolator(track, options);
    const ChasePlan plan(interpolator, kDistance, 0.5, 1 / kFps);
    Sampler sampler(interpolator);
    const double h = 1 / kFps;
    int behind = 0, frames = 0;
    for (double t = h; t + h <= 12; t += h, ++frames) {
      EXPECT_LE(std::fabs(plan.heading(t + h) - plan.heading(t)), kChaseTurnRate * h * (1 + 1e-9));
      const Vec3 travel = sampler.position(t + h) - sampler.position(t - h);
      const double off =
          wrapped(view_heading(plan, t, sampler.position(t)) - std::atan2(travel.z, travel.x));
      behind += std::fabs(off) < degrees_to_radians(10);
    }
    EXPECT_GT(behind, 0.9 * frames) << sense;
    // From 2 s to 10 s, 480 degrees the way the object went (away from the ends, where
    // the continuation by reflection bends the smoothed direction).
    EXPECT_NEAR(plan.heading(10) - plan.heading(2), sense * degrees_to_radians(480), 0.01) << sense;
  }
}

// No smoothing still smooths over one frame: the direction of travel is no finer.
TEST(ChasePlan, NoSmoothingMeansOneFrame) {
  const Track track =
      track_from("0, 0,0,0, 0,1,0,0\n1, 2,0,1, 0,1,0,0\n2, 2,0,3, 0,1,0,0\n3, 0,0,4, 0,1,0,0\n");
  const Interpolator interpolator(track, {});
  const ChasePlan none(interpolator, kDistance, 0, 1 / kFps);
  const ChasePlan one_frame(interpolator, kDistance, 1 / kFps, 1 / kFps);
  for (double t = 0; t <= 3; t += 0.05) EXPECT_DOUBLE_EQ(none.heading(t), one_frame.heading(t));
  // And one frame is not nothing: the corner at t = 1 is still turned at the rate limit.
  const double h = 1 / kFps;
  EXPECT_LE(std::fabs(none.heading(1 + h) - none.heading(1 - h)),
            2 * kChaseTurnRate * h * (1 + 1e-9));
}

}  // namespace
}  // namespace keyframe
