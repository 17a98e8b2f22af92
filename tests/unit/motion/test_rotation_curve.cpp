// Rotation curves: slerp, Shoemake's Bezier and squad, by the properties that make
// them worth having, and against GLM (squad) and a GLM-built Bezier.
#define GLM_FORCE_CTOR_INIT
#include <glm/gtc/quaternion.hpp>
#include <glm/gtx/quaternion.hpp>
#include <string>
#include <vector>

#include "keyframe/motion/interpolate.hpp"
#include "keyframe/motion/rotation_curve.hpp"
#include "test_support.hpp"

namespace keyframe {
namespace {

using test::kUnitTolerance;
using test::same_rotation;

constexpr RotationMode kSmoothModes[] = {RotationMode::bezier, RotationMode::squad};
constexpr RotationMode kAllModes[] = {RotationMode::slerp, RotationMode::bezier,
                                      RotationMode::squad};

struct Key {
  Vec3 axis;
  double degrees;
};

Track track_of(const std::vector<Key>& keys, bool spins = false) {
  std::string text;
  for (std::size_t i = 0; i < keys.size(); ++i) {
    char line[200];
    std::snprintf(line, sizeof line, "%zu, 0,0,0, %.17g,%.17g,%.17g, %.17g\n", i, keys[i].axis.x,
                  keys[i].axis.y, keys[i].axis.z, keys[i].degrees);
    text += line;
  }
  Diagnostics diagnostics("test");
  TrackOptions options;
  options.spins = spins;
  auto track = build_track(parse_keyframes(text, diagnostics), options, diagnostics);
  EXPECT_TRUE(track.has_value()) << text;
  return *track;
}

std::vector<Key> random_keys(test::Random& random, int n) {
  std::vector<Key> keys;
  for (int i = 0; i < n; ++i) keys.push_back({random.unit_vector(), random.uniform(-180, 180)});
  return keys;
}

Quat about(Vec3 axis, double degrees) {
  return quat_from_axis_angle(axis * (1 / length(axis)), degrees_to_radians(degrees));
}

// Angular velocity (radians per unit u) from q(a) to q(b), as axis * angle / (b - a).
Vec3 angular_velocity(Quat from, Quat to, double du) {
  Quat d = conjugate(from) * to;
  if (d.w < 0) d = -d;
  const Quat l = quat_log(d);
  return Vec3{l.x, l.y, l.z} * (2 / du);
}

TEST(RotationCurve, PassesThroughEveryKey) {
  test::Random random;
  const Track track = track_of(random_keys(random, 8));
  for (RotationMode mode : kAllModes) {
    const RotationCurve curve(track, mode, false);
    for (std::size_t i = 0; i + 1 < track.size(); ++i) {
      EXPECT_TRUE(same_rotation(curve.orientation(i, 0), track.orientation(i)));
      EXPECT_TRUE(same_rotation(curve.orientation(i, 1), track.orientation(i + 1)));
      EXPECT_TRUE(same_rotation(curve.orientation(i, 1e-9), track.orientation(i), 1e-7));
      EXPECT_TRUE(same_rotation(curve.orientation(i, 1 - 1e-9), track.orientation(i + 1), 1e-7));
    }
  }
}

TEST(RotationCurve, IsUnitEverywhere) {
  test::Random random;
  const Track track = track_of(random_keys(random, 10));
  for (RotationMode mode : kAllModes) {
    const RotationCurve curve(track, mode, false);
    for (std::size_t i = 0; i + 1 < track.size(); ++i) {
      for (double u = 0; u <= 1; u += 1.0 / 64) {
        EXPECT_NEAR(length(curve.orientation(i, u)), 1, kUnitTolerance);
      }
    }
  }
}

// Equal angle and time steps about one axis: the smooth curves are slerp itself.
TEST(RotationCurve, EqualStepsAboutOneAxisGiveConstantAngularSpeed) {
  const Vec3 axis{0.3, -0.5, 0.8};
  const Track track = track_of({{axis, 10}, {axis, 50}, {axis, 90}, {axis, 130}, {axis, 170}});
  for (RotationMode mode : kSmoothModes) {
    const RotationCurve curve(track, mode, false);
    for (std::size_t i = 0; i + 1 < track.size(); ++i) {
      for (double u = 0; u <= 1; u += 0.05) {
        const double degrees = 10 + 40 * (static_cast<double>(i) + u);
        EXPECT_TRUE(same_rotation(curve.orientation(i, u), about(axis, degrees), 1e-9))
            << "mode " << static_cast<int>(mode) << " segment " << i << " u " << u;
      }
    }
  }
}

// One-sided finite differences at every interior key, keys equally spaced in time.
TEST(RotationCurve, AngularVelocityIsContinuousAtKeysWhereSlerpsIsNot) {
  test::Random random;
  constexpr double h = 1e-5;
  double worst_smooth[2] = {0, 0}, smallest_slerp_jump = 1e9;
  for (int n = 0; n < 20; ++n) {
    const Track track = track_of(random_keys(random, 6));
    for (RotationMode mode : kAllModes) {
      const RotationCurve curve(track, mode, false);
      for (std::size_t i = 1; i + 1 < track.size(); ++i) {
        const Vec3 before =
            angular_velocity(curve.orientation(i - 1, 1 - h), curve.orientation(i - 1, 1), h);
        const Vec3 after = angular_velocity(curve.orientation(i, 0), curve.orientation(i, h), h);
        const double jump = length(after - before) / std::fmax(1.0, length(after));
        if (mode == RotationMode::slerp) {
          smallest_slerp_jump = std::fmin(smallest_slerp_jump, jump);
        } else {
          double& worst = worst_smooth[mode == RotationMode::bezier ? 0 : 1];
          worst = std::fmax(worst, jump);
          EXPECT_LT(jump, 1e-3) << "mode " << static_cast<int>(mode) << " key " << i;
        }
      }
    }
  }
  EXPECT_GT(smallest_slerp_jump, 1e-2);
  std::printf(
      "relative angular-velocity jump at interior keys: bezier %.3g, squad %.3g, "
      "slerp at least %.3g\n",
      worst_smooth[0], worst_smooth[1], smallest_slerp_jump);
}

// Keys 170 degrees apart, back and forth: a sign flip inside the construction would
// make the curve jump where a dot product changes sign.
TEST(RotationCurve, HasNoJumpsBetweenDistantKeys) {
  const Vec3 y{0, 1, 0}, x{1, 0, 0};
  const Track track = track_of({{y, 0}, {y, 170}, {x, 170}, {y, -10}, {y, 160}});
  for (RotationMode mode : kAllModes) {
    const RotationCurve curve(track, mode, false);
    for (std::size_t i = 0; i + 1 < track.size(); ++i) {
      Quat previous = curve.orientation(i, 0);
      for (double u = 1.0 / 256; u <= 1; u += 1.0 / 256) {
        const Quat q = curve.orientation(i, u);
        EXPECT_LT(test::rotation_angle_between(previous, q), 0.05)
            << "mode " << static_cast<int>(mode) << " segment " << i << " u " << u;
        previous = q;
      }
    }
  }
}

glm::dquat to_glm(Quat q) { return glm::dquat(q.w, q.x, q.y, q.z); }
Quat from_glm(glm::dquat q) { return {q.w, q.x, q.y, q.z}; }

// The keys in one hemisphere, with the phantom ends, all in GLM's types.
std::vector<glm::dquat> glm_keys_with_phantoms(const Track& track) {
  std::vector<glm::dquat> q;
  for (std::size_t i = 0; i < track.size(); ++i) {
    glm::dquat k = to_glm(track.orientation(i));
    if (!q.empty() && glm::dot(q.back(), k) < 0) k = -k;
    q.push_back(k);
  }
  auto reflect = [](glm::dquat p, glm::dquat about) {
    return about * (2 * glm::dot(p, about)) - p;
  };
  q.insert(q.begin(), reflect(q[1], q[0]));
  q.push_back(reflect(q[q.size() - 2], q.back()));
  return q;
}

TEST(RotationCurve, SquadMatchesGlm) {
  test::Random random;
  double worst = 0;
  for (int n = 0; n < 20; ++n) {
    const Track track = track_of(random_keys(random, 6));
    const RotationCurve curve(track, RotationMode::squad, false);
    const auto q = glm_keys_with_phantoms(track);  // q[k + 1] is key k
    for (std::size_t i = 0; i + 1 < track.size(); ++i) {
      const glm::dquat s1 = glm::intermediate(q[i], q[i + 1], q[i + 2]);
      const glm::dquat s2 = glm::intermediate(q[i + 1], q[i + 2], q[i + 3]);
      for (double u = 0.05; u < 1; u += 0.1) {
        const Quat expected = from_glm(glm::squad(q[i + 1], q[i + 2], s1, s2, u));
        const Quat actual = curve.orientation(i, u);
        worst = std::fmax(worst, std::fmin(length(actual - expected), length(actual + expected)));
        EXPECT_TRUE(same_rotation(actual, expected, 1e-9)) << "segment " << i << " u " << u;
      }
    }
  }
  std::printf("squad vs glm::squad/intermediate: largest deviation %.3g\n", worst);
}

TEST(RotationCurve, BezierMatchesShoemakesConstructionBuiltWithGlm) {
  test::Random random;
  double worst = 0;
  auto reflect = [](glm::dquat p, glm::dquat about) {
    return about * (2 * glm::dot(p, about)) - p;
  };
  for (int n = 0; n < 20; ++n) {
    const Track track = track_of(random_keys(random, 6));
    const RotationCurve curve(track, RotationMode::bezier, false);
    const auto q = glm_keys_with_phantoms(track);
    std::vector<glm::dquat> a(q.size()), b(q.size());
    for (std::size_t k = 1; k + 1 < q.size(); ++k) {
      const glm::dquat a_star = glm::normalize(reflect(q[k - 1], q[k]) + q[k + 1]);
      const glm::dquat b_star = reflect(a_star, q[k]);
      a[k] = glm::mix(q[k], a_star, 1.0 / 3.0);
      b[k] = glm::mix(q[k], b_star, 1.0 / 3.0);
    }
    for (std::size_t i = 0; i + 1 < track.size(); ++i) {
      const std::size_t k = i + 1;
      for (double u = 0.05; u < 1; u += 0.1) {
        const glm::dquat p01 = glm::mix(q[k], a[k], u), p12 = glm::mix(a[k], b[k + 1], u),
                         p23 = glm::mix(b[k + 1], q[k + 1], u);
        const Quat expected = from_glm(glm::mix(glm::mix(p01, p12, u), glm::mix(p12, p23, u), u));
        const Quat actual = curve.orientation(i, u);
        worst = std::fmax(worst, std::fmin(length(actual - expected), length(actual + expected)));
        EXPECT_TRUE(same_rotation(actual, expected, 1e-9)) << "segment " << i << " u " << u;
      }
    }
  }
  std::printf("bezier vs a GLM-built Shoemake construction: largest deviation %.3g\n", worst);
}

TEST(RotationCurve, SpinsTurnByTheAngleAsWritten) {
  const Vec3 y{0, 1, 0};
  for (RotationMode mode : kAllModes) {
    // 0 -> 720: two whole turns, at constant speed.
    const RotationCurve two_turns(track_of({{y, 0}, {y, 720}}, true), mode, true);
    for (double u = 0; u <= 1; u += 1.0 / 32) {
      EXPECT_TRUE(same_rotation(two_turns.orientation(0, u), about(y, 720 * u), 1e-9))
          << "mode " << static_cast<int>(mode) << " u " << u;
    }
    // 0 -> 270: three quarters of a turn the long way.
    const RotationCurve long_way(track_of({{y, 0}, {y, 270}}, true), mode, true);
    EXPECT_TRUE(same_rotation(long_way.orientation(0, 0.5), about(y, 135), 1e-9));
    // Without spins the same keys turn 90 degrees the other way.
    const RotationCurve short_way(track_of({{y, 0}, {y, 270}}), mode, false);
    EXPECT_TRUE(same_rotation(short_way.orientation(0, 0.5), about(y, -45), 1e-9));
  }
}

TEST(RotationCurve, SpinsLeaveOtherAxesAlone) {
  const RotationCurve curve(track_of({{{0, 1, 0}, 0}, {{1, 0, 0}, 270}}, true), RotationMode::slerp,
                            true);
  EXPECT_EQ(curve.piece_key_count(), 2u);
  EXPECT_TRUE(
      same_rotation(curve.orientation(0, 0.5), slerp_shortest(Quat{}, about({1, 0, 0}, 270), 0.5)));
}

TEST(RotationCurve, ShoemakesHelpers) {
  const Quat p = about({0, 0, 1}, 20), q = about({0, 0, 1}, 50);
  EXPECT_TRUE(same_rotation(quat_double(p, q), about({0, 0, 1}, 80)));
  EXPECT_TRUE(same_rotation(quat_bisect(p, q, Quat{}), about({0, 0, 1}, 35)));
  EXPECT_TRUE(same_rotation(quat_bisect(p, -p, q), q));  // opposite: the fallback
  const Quat l = quat_log(q);
  EXPECT_NEAR(l.z, degrees_to_radians(25), 1e-15);
  EXPECT_TRUE(same_rotation(quat_exp(l), q));
  EXPECT_TRUE(same_rotation(quat_exp(Quat{0, 0, 0, 0}), Quat{}));
}

}  // namespace
}  // namespace keyframe
