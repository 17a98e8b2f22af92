// Frame count, frame times and sampling around every key.
#include <algorithm>
#include <cmath>
#include <optional>
#include <string>

#include "keyframe/motion/sampler.hpp"
#include "track_support.hpp"

namespace keyframe {
namespace {

using test::kPositionTolerance;
using test::near_vec;
using test::same_rotation;

using test::make_track;

TEST(FrameTiming, CountsWholeFramesIncludingBothEnds) {
  EXPECT_EQ(frame_timing(0, 2.5, 30, 1000)->count, 76u);
  EXPECT_EQ(frame_timing(0, 1, 1, 1000)->count, 2u);
  EXPECT_EQ(frame_timing(5, 5, 30, 1000)->count, 1u);  // one key: a still
}

TEST(FrameTiming, RoundsDownWhenTheLastKeyFallsBetweenFrames) {
  EXPECT_EQ(frame_timing(0, 0.11, 30, 1000)->count, 4u);  // 3.3 frames of time
  EXPECT_EQ(frame_timing(0, 0.99, 1, 1000)->count, 1u);
}

TEST(FrameTiming, ToleratesRoundingOfWholeFrameDurations) {
  // (0.7 - 0.3) * 10 is 3.9999999999999996 and (0.3 - 0.1) * 10 is 1.9999999999999998:
  // whole numbers of frame steps, short by a rounding.
  ASSERT_LT((0.7 - 0.3) * 10, 4.0);
  EXPECT_EQ(frame_timing(0.3, 0.7, 10, 1000)->count, 5u);
  ASSERT_LT((0.3 - 0.1) * 10, 2.0);
  EXPECT_EQ(frame_timing(0.1, 0.3, 10, 1000)->count, 3u);
  EXPECT_EQ(frame_timing(0, 1.0 / 3.0, 3, 1000)->count, 2u);
}

// The frame count, written out here rather than taken from the sampler: frames stand at
// i / fps after the first key for i = 0, 1, ..., and frame i is in the clip when it is
// not past the last key by more than a billionth of a frame (the slack that lets a
// duration of a whole number of frames, up to rounding, keep its last frame). Counted
// in long double, so the expectation does not share the sampler's double rounding.
std::uint64_t expected_frame_count(long double duration, long double fps) {
  constexpr long double kSpecifiedSlack = 1e-9L;  // frames
  return static_cast<std::uint64_t>(std::floor(duration * fps + kSpecifiedSlack)) + 1;
}

// Durations just under and just over a whole number of frames: further than the slack
// drops the last frame, within it keeps it.
TEST(FrameTiming, CountsDurationsJustShortOfAndJustPastAWholeFrame) {
  struct Case {
    double start, end, fps;
    std::uint64_t frames;  // written out by hand, and checked against the formula too
  };
  const double f2997 = 29.97;
  const Case cases[] = {
      {0, 1 - 1e-7, 1, 1},  // 1e-7 of a frame short: the second frame would be after the key
      {0, 0.9995, 1, 1},
      {0, 1 - 1.05e-9, 1, 1},  // either side of the slack itself
      {0, 1 - 0.95e-9, 1, 2},
      {0, 1 - 1e-12, 1, 2},  // 1e-12 short: a rounding, within the slack
      {0, 1, 1, 2},
      {0, 1 + 1e-12, 1, 2},
      {0, 1 + 1e-7, 1, 2},
      {0, 2 - 1e-7, 1, 2},
      {10, 11 - 1e-7, 1, 1},  // the same away from t = 0
      {10, 11 - 1e-12, 1, 2},
      // 29.97 fps: 100 frame steps are 3.3366700033... s, not a decimal.
      {0, 100 / f2997, f2997, 101},
      {0, 100 / f2997 - 1e-7, f2997, 100},                // 3e-6 of a frame short
      {0, std::nextafter(100 / f2997, 0.0), f2997, 101},  // one ulp short
      {0, 100 / f2997 + 1e-7, f2997, 101},
      {0.1, 0.1 + 1000 / f2997, f2997, 1001},
      // A million frame steps at 30 fps, and a hair fewer.
      {0, 1e6 / 30, 30, 1000001},
      {0, 1e6 / 30 - 1e-6, 30, 1000000},                // 3e-5 of a frame short
      {0, std::nextafter(1e6 / 30, 0.0), 30, 1000001},  // 2e-10 of a frame short
      {0, 1e6 / 30 + 1e-6, 30, 1000001},
  };
  for (const Case& c : cases) {
    const std::optional<FrameTiming> timing = frame_timing(c.start, c.end, c.fps, 2000000);
    ASSERT_TRUE(timing.has_value());
    const long double duration = static_cast<long double>(c.end) - c.start;
    EXPECT_EQ(expected_frame_count(duration, c.fps), c.frames)
        << "the hand count of " << c.start << " .. " << c.end << " at " << c.fps;
    EXPECT_EQ(timing->count, c.frames) << c.start << " .. " << c.end << " s at " << c.fps << " fps";
    // The last frame is never after the last key by more than the slack (and the
    // rounding of a time a million frames in), and the next frame would be.
    const double last = timing->time(timing->count - 1), next = timing->time(timing->count);
    EXPECT_LE((last - c.end) * c.fps, 2e-9) << c.end;
    EXPECT_GT((next - c.end) * c.fps, 1e-9) << c.end;
  }
}

// Random clips against the formula written above.
TEST(FrameTiming, MatchesTheWrittenOutCountOnRandomClips) {
  test::Random random;
  int compared = 0;
  for (int n = 0; n < 20000; ++n) {
    const double fps = n % 3 == 0 ? 29.97 : n % 3 == 1 ? 24 : random.uniform(0.5, 240);
    const double start = random.uniform(-100, 100);
    // Near a whole number of frames half the time: the edge of the slack is where
    // counts differ.
    double steps = random.uniform(0, 5000);
    if (n % 2 == 0) steps = std::round(steps) + random.uniform(-1e-6, 1e-6);
    const double end = start + steps / fps;
    const std::optional<FrameTiming> timing = frame_timing(start, end, fps, 100000);
    ASSERT_TRUE(timing.has_value());
    const long double duration = static_cast<long double>(end) - start;
    const std::uint64_t expected = expected_frame_count(duration, fps);
    // Within a few ulps of the slack's edge, double and long double may round either
    // way: those few draws pin a rounding, not the rule, and are left out.
    const long double frames = duration * fps + 1e-9L;
    if (std::fabs(frames - std::round(frames)) < 1e-14L * std::max<long double>(1, frames))
      continue;
    ++compared;
    ASSERT_EQ(timing->count, expected) << start << " .. " << end << " s at " << fps << " fps";
  }
  EXPECT_GT(compared, 19900);
}

TEST(FrameTiming, TimesComeFromTheIndex) {
  const FrameTiming timing = *frame_timing(0.1, 1000.1, 29.97, 100000);
  ASSERT_EQ(timing.count, 29971u);
  for (std::uint64_t i = 0; i < timing.count; ++i) {
    ASSERT_EQ(timing.time(i), 0.1 + static_cast<double>(i) / 29.97);
  }
  EXPECT_LE(timing.time(timing.count - 1), 1000.1);
}

TEST(FrameTiming, RefusesMoreFramesThanTheLimit) {
  EXPECT_TRUE(frame_timing(0, 10, 30, 301).has_value());
  EXPECT_FALSE(frame_timing(0, 10, 30, 300).has_value());
  EXPECT_FALSE(frame_timing(0, 1e300, 30, UINT64_MAX).has_value());
}

constexpr const char* kThreeKeys =
    "0, 0,0,0, 0,1,0, 0\n"
    "1, 2,0,0, 0,1,0, 90\n"
    "3, 2,4,0, 1,0,0, 90\n";

TEST(Sampler, HoldsTheEndPosesOutsideTheKeys) {
  const Track track = make_track(kThreeKeys);
  const Interpolator interpolator(track, {});
  Sampler sampler(interpolator);
  EXPECT_TRUE(near_vec(sampler.pose(-5).position, track.position(0), 0));
  EXPECT_TRUE(same_rotation(sampler.pose(-5).orientation, track.orientation(0)));
  EXPECT_TRUE(near_vec(sampler.pose(99).position, track.position(2), 0));
  EXPECT_TRUE(same_rotation(sampler.pose(99).orientation, track.orientation(2)));
}

// At t - eps, t and t + eps around every key, and at both ends.
TEST(Sampler, IsExactAtEveryKeyAndContinuousAroundIt) {
  const Track track = make_track(kThreeKeys);
  const Interpolator interpolator(track, {});
  constexpr double kEps = 1e-7;  // s
  // Linear motion here is at most 2 units/s, turning at most 90 degrees/s.
  constexpr double kPositionStep = 2 * kEps * 1.001;
  constexpr double kQuatStep = (kPi / 2) * kEps;  // 4D arc of a 90 deg/s turn over eps
  for (std::size_t k = 0; k < track.size(); ++k) {
    Sampler sampler(interpolator);
    const double t = track.time(k);
    const Pose before = sampler.pose(t - kEps), at = sampler.pose(t),
               after = sampler.pose(t + kEps);
    EXPECT_TRUE(near_vec(at.position, track.position(k), kPositionTolerance)) << "key " << k;
    EXPECT_TRUE(same_rotation(at.orientation, track.orientation(k))) << "key " << k;
    EXPECT_TRUE(near_vec(before.position, at.position, kPositionStep)) << "key " << k;
    EXPECT_TRUE(near_vec(after.position, at.position, kPositionStep)) << "key " << k;
    EXPECT_TRUE(same_rotation(before.orientation, at.orientation, kQuatStep)) << "key " << k;
    EXPECT_TRUE(same_rotation(after.orientation, at.orientation, kQuatStep)) << "key " << k;
  }
}

TEST(Sampler, InterpolatesLinearlyWithinASegment) {
  const Track track = make_track(kThreeKeys);
  const Interpolator interpolator(track, {});
  Sampler sampler(interpolator);
  EXPECT_TRUE(near_vec(sampler.pose(0.25).position, {0.5, 0, 0}, kPositionTolerance));
  EXPECT_TRUE(near_vec(sampler.pose(2).position, {2, 2, 0}, kPositionTolerance));
  // u = (t - t_i) / (t_i+1 - t_i): half-way through the 2 s second segment at t = 2.
  const Quat expected = slerp_shortest(track.orientation(1), track.orientation(2), 0.5);
  EXPECT_TRUE(same_rotation(sampler.pose(2).orientation, expected));
}

TEST(Sampler, GivesTheSameAnswerInAnyOrder) {
  const Track track = make_track(kThreeKeys);
  const Interpolator interpolator(track, {});
  Sampler streaming(interpolator);
  for (double t : {0.0, 0.5, 1.0, 2.9, 3.0, 0.2, 1.5, -1.0, 2.5}) {
    Sampler fresh(interpolator);
    const Pose a = streaming.pose(t), b = fresh.pose(t);
    EXPECT_TRUE(near_vec(a.position, b.position, 0)) << "t = " << t;
    EXPECT_TRUE(same_rotation(a.orientation, b.orientation, 0)) << "t = " << t;
  }
}

TEST(Sampler, OneKeyIsAStill) {
  const Track track = make_track("0, 1,2,3, 0,0,1, 45\n");
  const Interpolator interpolator(track, {});
  Sampler sampler(interpolator);
  for (double t : {-1.0, 0.0, 1.0}) {
    EXPECT_TRUE(near_vec(sampler.pose(t).position, {1, 2, 3}, 0));
    EXPECT_TRUE(same_rotation(sampler.pose(t).orientation, track.orientation(0)));
  }
}

}  // namespace
}  // namespace keyframe

namespace keyframe {
namespace {

Ease ease_of(const char* spec) {
  std::string error;
  return make_ease(*parse_ease_spec(spec, error));
}

TEST(SamplerEase, SegmentScopeEasesInAndOutOfEveryKey) {
  const Track track = make_track(kThreeKeys);
  InterpolationOptions options;
  options.ease = ease_of("ease-in-out");
  const Interpolator interpolator(track, options);
  Sampler sampler(interpolator);
  for (std::size_t k = 0; k < track.size(); ++k) {
    EXPECT_TRUE(near_vec(sampler.pose(track.time(k)).position, track.position(k), 0));
  }
  // Symmetric curve: half-way in time is half-way along.
  EXPECT_TRUE(near_vec(sampler.pose(0.5).position, {1, 0, 0}, 1e-12));
  // Slow near the keys: a tenth of the segment's time covers a quarter of the linear
  // way (ease-in-out(0.1) = 0.0197, against 0.1).
  EXPECT_LT(sampler.pose(0.1).position.x, 0.25 * 0.2);
  EXPECT_GT(sampler.pose(0.9).position.x, 2 - 0.25 * 0.2);
}

TEST(SamplerEase, WholeScopeStartsAndEndsGentlyButKeepsTheKeysOnThePath) {
  const Track track = make_track(kThreeKeys);
  InterpolationOptions options;
  options.ease = ease_of("ease-in-out");
  options.ease_scope = EaseScope::whole;
  const Interpolator interpolator(track, options);
  Sampler sampler(interpolator);
  EXPECT_TRUE(near_vec(sampler.pose(0).position, track.position(0), 0));
  EXPECT_TRUE(near_vec(sampler.pose(3).position, track.position(2), 0));
  // The middle key (t = 1, a third of the time) is reached at the remapped time
  // t' = 3 ease^-1(1/3), not at 1.
  EXPECT_FALSE(near_vec(sampler.pose(1).position, track.position(1), 1e-3));
  EXPECT_LT(length(sampler.pose(0.03).position), 0.01);  // gentle start
}

TEST(SamplerEase, OvershootingCurvesRunPastTheKeyAndBack) {
  const Track track = make_track("0, 0,0,0, 0,1,0, 0\n1, 1,0,0, 0,1,0, 90\n");
  InterpolationOptions options;
  options.ease = Ease::cubic_bezier(0.3, 0, 0.5, 1.6);
  const Interpolator interpolator(track, options);
  Sampler sampler(interpolator);
  double farthest = 0;
  for (double t = 0; t <= 1; t += 0.01) {
    const Pose p = sampler.pose(t);
    farthest = std::fmax(farthest, p.position.x);
    EXPECT_NEAR(length(p.orientation), 1, test::kUnitTolerance);
  }
  EXPECT_GT(farthest, 1.05);
  EXPECT_TRUE(near_vec(sampler.pose(1).position, {1, 0, 0}, 0));
}

TEST(SamplerEase, AnOvershootPastTheEndsGoesOnByOneSegmentAtMost) {
  // The first segment lasts 1e-300 s: without the bound, an overshoot of 1 s before
  // the first key would be u = -1e300 on it.
  const Track track =
      make_track("0, 0,0,0, 0,1,0, 0\n1e-300, 1,0,0, 0,1,0, 10\n2, 5,0,0, 0,1,0, 20\n");
  InterpolationOptions options;
  options.ease = Ease::monotone_table({0, 0.3, 0.6, 1}, {0, -1, 2, 1});  // y from -1 to 2
  options.ease_scope = EaseScope::whole;
  const Interpolator interpolator(track, options);
  Sampler sampler(interpolator);
  double lowest = 0, highest = 0;
  for (int i = 0; i <= 200; ++i) {
    const Pose pose = sampler.pose(i / 100.0);
    ASSERT_TRUE(std::isfinite(pose.position.x)) << i;
    ASSERT_NEAR(length(pose.orientation), 1.0, 1e-12) << i;
    lowest = std::fmin(lowest, pose.position.x);
    highest = std::fmax(highest, pose.position.x);
  }
  // Back by one first segment (x from 0 to -1), on by one last segment (to 5 + 4).
  EXPECT_NEAR(lowest, -1, 1e-9);
  EXPECT_NEAR(highest, 9, 1e-9);
}

}  // namespace
}  // namespace keyframe

namespace keyframe {
namespace {

// An independent rate: the pose at t - h and t + h (or one side of a key), by the
// difference of positions and the angle between orientations.
struct ReferenceRates {
  double speed, angular_speed;  // units/s, degrees/s
};
ReferenceRates difference_rates(Sampler& sampler, double t0, double t1) {
  const Pose a = sampler.pose(t0), b = sampler.pose(t1);
  const double dt = t1 - t0;
  // The angle from the components of a conj(a) b, as acos of a dot near 1 is too coarse
  // for the small angles of a short step: 2 asin(|v|), for q and -q alike.
  const Quat& p = a.orientation;
  const Quat& q = b.orientation;
  const Vec3 v{p.w * q.x - p.x * q.w - p.y * q.z + p.z * q.y,
               p.w * q.y + p.x * q.z - p.y * q.w - p.z * q.x,
               p.w * q.z - p.x * q.y + p.y * q.x - p.z * q.w};
  const double turn = 2 * std::asin(std::fmin(1.0, length(v)));
  return {length(b.position - a.position) / dt, turn / dt * 180 / kPi};
}

// Rates are compared in their own units, relative to the clip's typical rate: the
// central difference over 2e-6 s is good to about 1e-8 of it, a one-sided one over
// 1e-7 s to about 1e-6.
constexpr double kRateTolerance = 1e-5;  // relative

TEST(SamplerRates, AgreeWithDifferencesOfThePoseInEveryMode) {
  const std::string keys =
      "0, 0,0,0, 0,1,0, 0\n0.8, 2,1,0, 0,1,0, 70\n1.5, 3,-1,2, 1,1,0, 150\n"
      "3, 1,0,4, 0,0,1, 40\n3.4, 0,2,3, 1,0,0, 10\n";
  const Track track = make_track(keys);
  const Ease eases[] = {
      Ease(), Ease::cubic_bezier(0.25, 0.1, 0.25, 1.0), Ease::cubic_bezier(0.42, 0, 0.58, 1),
      Ease::cubic_bezier(0.3, -0.4, 0.7, 1.4), Ease::monotone_table({0, 0.3, 1}, {0, 0.6, 1})};
  test::Random random;
  int compared = 0;
  for (TranslationMode translation : {TranslationMode::linear, TranslationMode::catmull_rom,
                                      TranslationMode::centripetal, TranslationMode::chordal}) {
    for (RotationMode rotation : {RotationMode::slerp, RotationMode::bezier, RotationMode::squad}) {
      for (const Ease& ease : eases) {
        for (EaseScope scope : {EaseScope::segment, EaseScope::whole}) {
          for (SpeedMode speed : {SpeedMode::keys, SpeedMode::constant}) {
            InterpolationOptions options;
            options.translation = translation;
            options.rotation = rotation;
            options.ease = ease;
            options.ease_scope = scope;
            options.speed = speed;
            const Interpolator interpolator(track, options);
            Sampler sampler(interpolator);
            for (int i = 0; i < 12; ++i) {
              double t = random.uniform(0.001, 3.399);
              // Not within a difference step of a key, where the rates have corners.
              bool near_key = false;
              for (double k : track.times()) near_key = near_key || std::fabs(t - k) < 1e-3;
              if (near_key) continue;
              const MotionRates rates = sampler.rates(t);
              const ReferenceRates ref = difference_rates(sampler, t - 1e-6, t + 1e-6);
              const double scale_speed = 1 + ref.speed, scale_turn = 10 + ref.angular_speed;
              ASSERT_NEAR(rates.speed, ref.speed, kRateTolerance * scale_speed)
                  << "t " << t << " translation " << static_cast<int>(translation) << " ease "
                  << &ease - eases << " scope " << static_cast<int>(scope) << " speed "
                  << static_cast<int>(speed);
              ASSERT_NEAR(rates.angular_speed, ref.angular_speed, kRateTolerance * scale_turn)
                  << "t " << t << " rotation " << static_cast<int>(rotation) << " ease "
                  << &ease - eases << " scope " << static_cast<int>(scope);
              ++compared;
            }
          }
        }
      }
    }
  }
  EXPECT_GT(compared, 2000);
}

// At a key the rates are those of the segment that starts there (the last key: the
// one that ends there), as the one-sided difference on that side finds them.
TEST(SamplerRates, AtEveryKeyAreTheOneSidedRates) {
  const Track track = make_track(
      "0, 0,0,0, 0,1,0, 0\n1, 2,0,0, 0,1,0, 90\n2, 2,3,0, 1,0,0, 45\n2.5, 0,3,0, 1,0,0, 0\n");
  for (TranslationMode translation : {TranslationMode::linear, TranslationMode::catmull_rom}) {
    InterpolationOptions options;
    options.translation = translation;
    const Interpolator interpolator(track, options);
    Sampler sampler(interpolator);
    for (std::size_t k = 0; k < track.size(); ++k) {
      const double t = track.time(k);
      const bool last = k + 1 == track.size();
      const ReferenceRates ref =
          last ? difference_rates(sampler, t - 1e-7, t) : difference_rates(sampler, t, t + 1e-7);
      const MotionRates rates = sampler.rates(t);
      EXPECT_NEAR(rates.speed, ref.speed, kRateTolerance * (1 + ref.speed)) << "key " << k;
      EXPECT_NEAR(rates.angular_speed, ref.angular_speed, kRateTolerance * (10 + ref.angular_speed))
          << "key " << k;
    }
  }
}

TEST(SamplerRates, KnownValues) {
  // 2 keys: a straight line at |d| / T and one arc at theta / T.
  const Track two = make_track("0, 0,0,0, 0,1,0, 0\n2, 3,4,0, 0,1,0, 90\n");
  const Interpolator linear(two, {});
  Sampler sampler(linear);
  for (double t : {0.0, 0.3, 1.0, 2.0}) {
    EXPECT_NEAR(sampler.rates(t).speed, 2.5, 1e-12) << t;
    EXPECT_NEAR(sampler.rates(t).angular_speed, 45, 1e-8) << t;
  }
  // Held before the first key and after the last.
  EXPECT_EQ(sampler.rates(-1).speed, 0);
  EXPECT_EQ(sampler.rates(2.5).angular_speed, 0);
  // ease-in-out on every segment: at rest at each key, 1.5 times the mean in the middle
  // (y'(1/2) of cubic-bezier(0.42, 0, 0.58, 1) is 1.5 / (3 (1 - 0.42) - ... )): compare
  // with the ease's own slope.
  InterpolationOptions eased;
  eased.ease = Ease::cubic_bezier(0.42, 0, 0.58, 1);
  const Interpolator in_out(two, eased);
  Sampler eased_sampler(in_out);
  EXPECT_NEAR(eased_sampler.rates(0).speed, 0, 1e-12);
  EXPECT_NEAR(eased_sampler.rates(2).speed, 0, 1e-12);
  EXPECT_NEAR(eased_sampler.rates(1).speed, 2.5 * eased.ease.slope(0.5), 1e-12);
  // One key: nothing moves.
  const Track still = make_track("1, 1,2,3, 0,1,0, 30\n");
  const Interpolator one(still, {});
  Sampler still_sampler(one);
  EXPECT_EQ(still_sampler.rates(1).speed, 0);
  EXPECT_EQ(still_sampler.rates(1).angular_speed, 0);
  // Constant speed: the path's length over the clip's duration, everywhere.
  const Track bent = make_track("0, 0,0,0, 0,1,0, 0\n1, 1,0,0, 0,1,0, 0\n3, 1,2,0, 0,1,0, 0\n");
  InterpolationOptions constant;
  constant.speed = SpeedMode::constant;
  const Interpolator even(bent, constant);
  Sampler even_sampler(even);
  for (double t : {0.0, 0.5, 1.0, 2.2, 3.0}) EXPECT_NEAR(even_sampler.rates(t).speed, 1, 1e-9) << t;
}

}  // namespace
}  // namespace keyframe

namespace keyframe {
namespace {

// A whole-clip ease that overshoots by more than the short last segment: u is held at
// its bound (kEaseHighestY) there, so the pose stands still, and so must the rates.
TEST(SamplerRates, AnOvershootHeldAtItsBoundHasNoRate) {
  const Track track =
      make_track("0, 0,0,0, 0,1,0, 0\n1, 2,0,0, 0,1,0, 90\n1.02, 2,1,0, 0,1,0, 100\n");
  InterpolationOptions options;
  options.ease = Ease::cubic_bezier(0.3, -0.4, 0.7, 1.4);
  options.ease_scope = EaseScope::whole;
  const Interpolator interpolator(track, options);
  Sampler sampler(interpolator);
  int held = 0;
  for (int i = 1; i < 1020; ++i) {
    const double t = i * 1e-3;
    const Pose a = sampler.pose(t - 1e-6), b = sampler.pose(t + 1e-6);
    if (length(a.position - b.position) != 0) continue;  // moving: compared elsewhere
    ++held;
    EXPECT_EQ(sampler.rates(t).speed, 0) << t;
    EXPECT_EQ(sampler.rates(t).angular_speed, 0) << t;
  }
  EXPECT_GT(held, 50);  // the bound holds the pose over a good part of the overshoot
}

// The most whole turns between two keys (--spins, kMaxSpinTurns): the rate is the angle
// as written over the time, the difference step far from aliasing.
TEST(SamplerRates, ManyTurnsWithSpins) {
  Diagnostics diagnostics("test");
  TrackOptions spins;
  spins.spins = true;
  const auto track =
      build_track(parse_keyframes("0, 0,0,0, 0,1,0, 0\n2, 0,0,0, 0,1,0, 360000\n", diagnostics),
                  spins, diagnostics);
  ASSERT_TRUE(track.has_value());
  InterpolationOptions options;
  options.spins = true;
  for (RotationMode rotation : {RotationMode::slerp, RotationMode::bezier, RotationMode::squad}) {
    options.rotation = rotation;
    const Interpolator interpolator(*track, options);
    Sampler sampler(interpolator);
    for (double t : {0.0, 0.25, 1.0, 1.7, 2.0}) {
      EXPECT_NEAR(sampler.rates(t).angular_speed, 180000, 180000 * 1e-9) << t;
    }
  }
}

}  // namespace
}  // namespace keyframe

namespace keyframe {
namespace {

// The sampler puts the object at a key's place at each time key_passing_times() gives,
// and every key is passed: checked against the pose itself, in the modes whose clock is
// not t (a whole-clip ease, constant speed, both) and in the default one.
TEST(KeyPassingTimes, AreWhenTheObjectIsAtEachKey) {
  const Track track = make_track(
      "0, 0,0,0, 0,1,0, 0\n0.8, 2,1,0, 0,1,0, 70\n1.5, 3,-1,2, 1,1,0, 150\n3.4, 0,2,3, 1,0,0, "
      "10\n");
  struct Case {
    Ease ease;
    EaseScope scope;
    SpeedMode speed;
    std::size_t passes;  // how many times keys are passed in all
  };
  const Ease overshoot = Ease::cubic_bezier(0.3, -0.4, 0.7, 1.4);
  const Case cases[] = {
      {Ease(), EaseScope::segment, SpeedMode::keys, 4},
      {Ease::cubic_bezier(0.42, 0, 0.58, 1), EaseScope::whole, SpeedMode::keys, 4},
      {Ease(), EaseScope::segment, SpeedMode::constant, 4},
      {Ease::cubic_bezier(0.25, 0.1, 0.25, 1), EaseScope::whole, SpeedMode::constant, 4},
      // Back past the first key and on past the last: each of those two passed twice.
      {overshoot, EaseScope::whole, SpeedMode::keys, 6},
  };
  for (const Case& c : cases) {
    InterpolationOptions options;
    options.translation = TranslationMode::catmull_rom;
    options.ease = c.ease;
    options.ease_scope = c.scope;
    options.speed = c.speed;
    const Interpolator interpolator(track, options);
    Sampler sampler(interpolator);
    const std::vector<double> times = key_passing_times(interpolator);
    EXPECT_EQ(times.size(), c.passes) << &c - cases;
    EXPECT_TRUE(std::is_sorted(times.begin(), times.end()));
    std::vector<int> passed(track.size(), 0);
    for (const double t : times) {
      double nearest = 1e300;
      std::size_t key = 0;
      for (std::size_t k = 0; k < track.size(); ++k) {
        const double d = length(sampler.position(t) - track.position(k));
        if (d < nearest) nearest = d, key = k;
      }
      EXPECT_LT(nearest, 1e-9) << "case " << &c - cases << " at t " << t;
      ++passed[key];
    }
    for (std::size_t k = 0; k < track.size(); ++k) EXPECT_GE(passed[k], 1) << "key " << k;
    if (c.scope == EaseScope::segment && c.speed == SpeedMode::keys) {
      EXPECT_EQ(times, track.times());
    }
  }
}

}  // namespace
}  // namespace keyframe
