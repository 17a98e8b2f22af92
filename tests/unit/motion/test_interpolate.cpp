// slerp and the Interpolator, checked by the properties that define them.
#include "keyframe/motion/interpolate.hpp"
#include "track_support.hpp"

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

#include <algorithm>
#include <cstdio>
#include <vector>

#include "keyframe/motion/sampler.hpp"

namespace keyframe {
namespace {

// --tangents time, measured from sampled poses alone (not from any derivative of the
// code's): the one-sided velocities just before and just after every interior key, by
// differences over kJumpStep.
constexpr double kJumpStep = 1e-6;  // s: a sampling rate of a million frames a second

// A random track of 6 keys with durations from 0.3 to 1.1 s, as animators time them.
std::string uneven_track(test::Random& random) {
  std::string text;
  double t = 0;
  Quat previous{1, 0, 0, 0};
  for (int k = 0; k < 6; ++k) {
    const Vec3 p{random.uniform(-5, 5), random.uniform(-5, 5), random.uniform(-5, 5)};
    // Each key within 120 degrees of the one before: the curves are smooth between.
    const Vec3 axis = random.unit_vector();
    const Quat step = quat_from_axis_angle(axis, random.uniform(-2.1, 2.1));
    const Quat q = normalized(previous * step);
    previous = q;
    const double half = std::acos(std::clamp(q.w, -1.0, 1.0));
    const double s = std::sin(half);
    const Vec3 a = s > 1e-9 ? Vec3{q.x / s, q.y / s, q.z / s} : Vec3{0, 1, 0};
    char line[256];
    std::snprintf(line, sizeof line, "%.17g, %.17g,%.17g,%.17g, %.17g,%.17g,%.17g, %.17g\n", t, p.x,
                  p.y, p.z, a.x, a.y, a.z, 2 * half * 180 / kPi);
    text += line;
    t += random.uniform(0.3, 1.1);
  }
  return text;
}

Vec3 world_angular_velocity(Quat a, Quat b, double dt) {
  // b = r a for the small rotation r = b conj(a): omega = 2 vec(r) / dt (w >= 0 side).
  const Quat r = b * Quat{a.w, -a.x, -a.y, -a.z};
  const double sign = r.w < 0 ? -1 : 1;
  return Vec3{r.x, r.y, r.z} * (2 * sign / dt);
}

struct Jumps {
  double speed = 0, turn = 0;  // the largest |v+ - v-| / max(|v-|, |v+|) at a key
};

Jumps largest_jumps(const Track& track, const InterpolationOptions& options) {
  const Interpolator interpolator(track, options);
  Sampler sampler(interpolator);
  Jumps jumps;
  for (std::size_t k = 1; k + 1 < track.size(); ++k) {
    const double t = track.time(k), h = kJumpStep;
    const Pose before = sampler.pose(t - h), at = sampler.pose(t), after = sampler.pose(t + h);
    const Vec3 v0 = (at.position - before.position) * (1 / h);
    const Vec3 v1 = (after.position - at.position) * (1 / h);
    const Vec3 w0 = world_angular_velocity(before.orientation, at.orientation, h);
    const Vec3 w1 = world_angular_velocity(at.orientation, after.orientation, h);
    jumps.speed = std::max(jumps.speed, length(v1 - v0) / std::max(length(v0), length(v1)));
    jumps.turn = std::max(jumps.turn, length(w1 - w0) / std::max(length(w0), length(w1)));
  }
  return jumps;
}

TEST(TimeTangents, VelocityAndAngularVelocityAreContinuousAtEveryKey) {
  test::Random random;
  double worst_keys_speed = 0, worst_keys_turn = 0, worst_time = 0;
  for (int trial = 0; trial < 40; ++trial) {
    const Track track = test::make_track(uneven_track(random));
    for (TranslationMode translation :
         {TranslationMode::catmull_rom, TranslationMode::centripetal, TranslationMode::chordal}) {
      for (RotationMode rotation : {RotationMode::bezier, RotationMode::squad}) {
        InterpolationOptions options;
        options.translation = translation;
        options.rotation = rotation;
        const Jumps keys = largest_jumps(track, options);
        worst_keys_speed = std::max(worst_keys_speed, keys.speed);
        worst_keys_turn = std::max(worst_keys_turn, keys.turn);
        options.tangents = TangentMode::time;
        const Jumps time = largest_jumps(track, options);
        worst_time = std::max({worst_time, time.speed, time.turn});
        EXPECT_LE(time.speed, 0.02)
            << "trial " << trial << " translation " << static_cast<int>(translation);
        EXPECT_LE(time.turn, 0.02)
            << "trial " << trial << " rotation " << static_cast<int>(rotation);
      }
    }
  }
  std::printf("largest jumps at a key: keys %.3f (speed) and %.3f (turn), time %.2g\n",
              worst_keys_speed, worst_keys_turn, worst_time);
  // The measurement sees the jumps that --tangents time removes.
  EXPECT_GT(worst_keys_speed, 0.3);
  EXPECT_GT(worst_keys_turn, 0.3);
}

// With --spins the pieces of a segment are keys of the rotation curve, sharing their
// segment's duration: the angular velocity is continuous across pieces and keys alike.
TEST(TimeTangents, SpinsTurnAtAContinuousRate) {
  TrackOptions spins;
  spins.spins = true;
  const Track track = test::make_track(
      "0, 0,0,0, 0,1,0, 0\n0.4, 1,0,0, 0,1,0, 400\n1.5, 2,1,0, 0,1,0, 500\n2, 3,0,0, 0,1,0, 1300\n"
      "3.1, 3,1,1, 0,1,0, 1350\n",
      spins);
  for (RotationMode rotation : {RotationMode::bezier, RotationMode::squad}) {
    InterpolationOptions options;
    options.rotation = rotation;
    options.spins = true;
    EXPECT_GT(largest_jumps(track, options).turn, 0.3);
    options.tangents = TangentMode::time;
    EXPECT_LE(largest_jumps(track, options).turn, 0.02) << static_cast<int>(rotation);
  }
}

TEST(TimeTangents, KeysAreStillPassedAtTheirTimesOnTheUnitSphere) {
  test::Random random;
  for (int trial = 0; trial < 20; ++trial) {
    const Track track = test::make_track(uneven_track(random));
    for (RotationMode rotation : {RotationMode::bezier, RotationMode::squad}) {
      InterpolationOptions options;
      options.translation = TranslationMode::centripetal;
      options.rotation = rotation;
      options.tangents = TangentMode::time;
      const Interpolator interpolator(track, options);
      Sampler sampler(interpolator);
      for (std::size_t k = 0; k < track.size(); ++k) {
        const Pose pose = sampler.pose(track.time(k));
        EXPECT_TRUE(test::near_vec(pose.position, track.position(k), 1e-9));
        EXPECT_TRUE(same_rotation(pose.orientation, track.orientation(k), 1e-9));
      }
      for (int i = 0; i < 200; ++i) {
        const double t = random.uniform(track.start_time(), track.end_time());
        EXPECT_NEAR(length(sampler.pose(t).orientation), 1, 1e-12);
      }
    }
  }
}

// An independent implementation: the Catmull-Rom spline with the keys' times as knots,
// evaluated by the Barry-Goldman pyramid of linear interpolations (the textbook
// definition, no tangents), with mirrored phantom keys at mirrored times.
Vec3 barry_goldman(const Track& track, double t) {
  const std::size_t n = track.size();
  std::size_t i = 0;
  while (i + 2 < n && t >= track.time(i + 1)) ++i;
  auto key = [&](long j) {
    if (j < 0) return track.position(0) * 2 - track.position(1);
    if (j >= static_cast<long>(n)) return track.position(n - 1) * 2 - track.position(n - 2);
    return track.position(static_cast<std::size_t>(j));
  };
  auto time = [&](long j) {
    if (j < 0) return 2 * track.time(0) - track.time(1);
    if (j >= static_cast<long>(n)) return 2 * track.time(n - 1) - track.time(n - 2);
    return track.time(static_cast<std::size_t>(j));
  };
  const long s = static_cast<long>(i);
  return test::barry_goldman({key(s - 1), key(s), key(s + 1), key(s + 2)},
                             {time(s - 1), time(s), time(s + 1), time(s + 2)}, t);
}

TEST(TimeTangents, CatmullRomIsTheSplineWithTheKeysTimesAsKnots) {
  test::Random random;
  for (int trial = 0; trial < 20; ++trial) {
    const Track track = test::make_track(uneven_track(random));
    InterpolationOptions options;
    options.translation = TranslationMode::catmull_rom;
    options.tangents = TangentMode::time;
    const Interpolator interpolator(track, options);
    Sampler sampler(interpolator);
    for (int i = 0; i <= 500; ++i) {
      const double t = track.start_time() + (track.end_time() - track.start_time()) * i / 500;
      EXPECT_TRUE(test::near_vec(sampler.position(t), barry_goldman(track, t), 1e-9))
          << "trial " << trial << " t " << t;
    }
  }
}

// The keys curve of --translation centripetal or chordal, written out independently: the
// Catmull-Rom spline whose knots are the distances |p_{j+1} - p_j|^alpha (reflected
// phantom keys at both ends), by the Barry-Goldman pyramid. Its tangent at key i in the
// knot parameter s, dp/ds, by a central difference of the pyramid of the segment
// starting there (a cubic in s, smooth through s_i), and the knot steps either side.
struct KnotTangent {
  Vec3 dp_ds;
  double step_before = 0, step_after = 0;  // s_i - s_{i-1}, s_{i+1} - s_i
};
KnotTangent knot_tangent(const Track& track, std::size_t i, double alpha) {
  const std::size_t n = track.size();
  const auto key = [&](long j) {
    if (j < 0) return track.position(0) * 2 - track.position(1);
    if (j >= static_cast<long>(n)) return track.position(n - 1) * 2 - track.position(n - 2);
    return track.position(static_cast<std::size_t>(j));
  };
  // The pyramid of segment s0 .. s0 + 1 (or of the last segment at the last key).
  const long first = static_cast<long>(std::min(i, n - 2));
  Vec3 p[4];
  double knots[4];
  for (int m = 0; m < 4; ++m) {
    p[m] = key(first - 1 + m);
    knots[m] = m == 0 ? 0 : knots[m - 1] + std::pow(length(p[m] - p[m - 1]), alpha);
  }
  const int at = i == static_cast<std::size_t>(first) ? 1 : 2;  // key i is p[at]
  const double s = knots[at], h = 1e-5 * (knots[2] - knots[1]);
  KnotTangent out;
  out.dp_ds =
      (test::barry_goldman(p, knots, s + h) - test::barry_goldman(p, knots, s - h)) * (1 / (2 * h));
  out.step_before =
      std::pow(length(key(static_cast<long>(i)) - key(static_cast<long>(i) - 1)), alpha);
  out.step_after =
      std::pow(length(key(static_cast<long>(i) + 1) - key(static_cast<long>(i))), alpha);
  return out;
}

// The documented velocity of --tangents time for centripetal and chordal
// (docs/interpolation.md): at a key between two segments, the keys curve's tangent there
// at the mean rate of its knot parameter over the two segments,
//   v_i = dp/ds (s_{i+1} - s_{i-1}) / (t_{i+1} - t_{i-1}),
// and at the first and last keys the keys curve's own velocity. Measured in time, from
// the sampler's positions just before and just after each key (one-sided differences of
// second order), so both sides of a key must have it.
TEST(TimeTangents, CentripetalAndChordalVelocityIsTheKeysTangentAtTheMeanKnotRate) {
  test::Random random;
  double worst = 0, outgoing_alone = 0;
  for (int trial = 0; trial < 20; ++trial) {
    const Track track = test::make_track(uneven_track(random));
    const std::size_t n = track.size();
    for (const auto& [translation, alpha] :
         {std::pair{TranslationMode::centripetal, 0.5}, std::pair{TranslationMode::chordal, 1.0}}) {
      InterpolationOptions options;
      options.translation = translation;
      options.tangents = TangentMode::time;
      const Interpolator interpolator(track, options);
      Sampler sampler(interpolator);
      for (std::size_t i = 0; i < n; ++i) {
        const KnotTangent k = knot_tangent(track, i, alpha);
        const double t = track.time(i);
        const double before = i > 0 ? t - track.time(i - 1) : 0;
        const double after = i + 1 < n ? track.time(i + 1) - t : 0;
        Vec3 expected;
        if (i == 0) {
          expected = k.dp_ds * (k.step_after / after);
        } else if (i + 1 == n) {
          expected = k.dp_ds * (k.step_before / before);
        } else {
          expected = k.dp_ds * ((k.step_before + k.step_after) / (before + after));
          // What the outgoing side's tangent alone would give: the keys curve's rate on
          // that segment. The tracks are uneven enough for the two to differ.
          const Vec3 alone = k.dp_ds * (k.step_after / after);
          outgoing_alone = std::max(outgoing_alone, length(alone - expected) / length(expected));
        }
        const double h = 1e-5;
        const auto p = [&](double time) { return sampler.position(time); };
        const double tolerance = 1e-6 * length(expected) + 1e-9;
        if (i + 1 < n) {
          const Vec3 right = (p(t) * -3 + p(t + h) * 4 - p(t + 2 * h)) * (1 / (2 * h));
          worst = std::max(worst, length(right - expected) / length(expected));
          EXPECT_TRUE(test::near_vec(right, expected, tolerance))
              << "trial " << trial << " alpha " << alpha << " key " << i << " after";
        }
        if (i > 0) {
          const Vec3 left = (p(t) * 3 - p(t - h) * 4 + p(t - 2 * h)) * (1 / (2 * h));
          worst = std::max(worst, length(left - expected) / length(expected));
          EXPECT_TRUE(test::near_vec(left, expected, tolerance))
              << "trial " << trial << " alpha " << alpha << " key " << i << " before";
        }
      }
    }
  }
  std::printf(
      "--tangents time, centripetal and chordal: velocity at the keys within %.2g of the "
      "keys curve's tangent at the mean knot rate (the outgoing side alone: up to %.2f off)\n",
      worst, outgoing_alone);
  EXPECT_GT(outgoing_alone, 0.2);
}

}  // namespace
}  // namespace keyframe
