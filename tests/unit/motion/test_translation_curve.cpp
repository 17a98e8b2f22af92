// Translation curves: through every key, against GLM's Catmull-Rom and against the
// Barry-Goldman pyramid written out here, and their end and degenerate cases.
#define GLM_FORCE_CTOR_INIT
#include <glm/gtx/spline.hpp>
#include <glm/vec3.hpp>
#include <string>
#include <vector>

#include "keyframe/motion/translation_curve.hpp"
#include "test_support.hpp"

namespace keyframe {
namespace {

using test::near_vec;

constexpr TranslationMode kAllModes[] = {TranslationMode::linear, TranslationMode::catmull_rom,
                                         TranslationMode::centripetal, TranslationMode::chordal};
constexpr TranslationMode kSplineModes[] = {TranslationMode::catmull_rom,
                                            TranslationMode::centripetal, TranslationMode::chordal};

Track track_of(const std::vector<Vec3>& points) {
  std::string text;
  for (std::size_t i = 0; i < points.size(); ++i) {
    text += std::to_string(i) + ", " + std::to_string(points[i].x) + ", " +
            std::to_string(points[i].y) + ", " + std::to_string(points[i].z) + ", 0,1,0, 0\n";
  }
  Diagnostics diagnostics("test");
  auto track = build_track(parse_keyframes(text, diagnostics), {}, diagnostics);
  EXPECT_TRUE(track.has_value()) << text;
  return *track;
}

std::vector<Vec3> random_points(test::Random& random, int n) {
  std::vector<Vec3> points;
  for (int i = 0; i < n; ++i) {
    points.push_back({random.uniform(-5, 5), random.uniform(-5, 5), random.uniform(-5, 5)});
  }
  return points;
}

// The Barry-Goldman pyramid with the knot steps |p_{j+1} - p_j|^alpha, at u.
Vec3 barry_goldman(Vec3 p0, Vec3 p1, Vec3 p2, Vec3 p3, double alpha, double u) {
  const double t0 = 0;
  const double t1 = t0 + std::pow(length(p1 - p0), alpha);
  const double t2 = t1 + std::pow(length(p2 - p1), alpha);
  const double t3 = t2 + std::pow(length(p3 - p2), alpha);
  return test::barry_goldman({p0, p1, p2, p3}, {t0, t1, t2, t3}, t1 + u * (t2 - t1));
}

// The four keys around segment i, with the reflected phantoms at the ends.
std::array<Vec3, 4> neighbourhood(const Track& track, std::size_t i) {
  std::vector<Vec3> p;
  for (std::size_t k = 0; k < track.size(); ++k) p.push_back(track.position(k));
  const std::size_t n = p.size();
  return {i == 0 ? p[0] * 2 - p[1] : p[i - 1], p[i], p[i + 1],
          i + 2 < n ? p[i + 2] : p[n - 1] * 2 - p[n - 2]};
}

glm::dvec3 to_glm(Vec3 v) { return {v.x, v.y, v.z}; }

TEST(TranslationCurve, PassesExactlyThroughEveryKey) {
  test::Random random;
  const auto points = random_points(random, 7);
  const Track track = track_of(points);
  for (TranslationMode mode : kAllModes) {
    const TranslationCurve curve(track, mode);
    for (std::size_t i = 0; i + 1 < points.size(); ++i) {
      EXPECT_TRUE(near_vec(curve.position(i, 0), track.position(i), 0));
      EXPECT_TRUE(near_vec(curve.position(i, 1), track.position(i + 1), 0));
      // and continuously: just inside the segment is just beside the key
      EXPECT_TRUE(near_vec(curve.position(i, 1e-9), track.position(i), 1e-6));
      EXPECT_TRUE(near_vec(curve.position(i, 1 - 1e-9), track.position(i + 1), 1e-6));
    }
  }
}

TEST(TranslationCurve, UniformMatchesGlmCatmullRom) {
  test::Random random;
  double worst = 0;
  for (int n = 0; n < 20; ++n) {
    const auto points = random_points(random, 6);
    const Track track = track_of(points);
    const TranslationCurve curve(track, TranslationMode::catmull_rom);
    for (std::size_t i = 0; i + 1 < points.size(); ++i) {
      const auto q = neighbourhood(track, i);
      for (double u = 0.05; u < 1; u += 0.1) {
        const glm::dvec3 g =
            glm::catmullRom(to_glm(q[0]), to_glm(q[1]), to_glm(q[2]), to_glm(q[3]), u);
        const double d = length(curve.position(i, u) - Vec3{g.x, g.y, g.z});
        worst = std::fmax(worst, d);
        EXPECT_LT(d, 1e-12) << "segment " << i << " u " << u;
      }
    }
  }
  RecordProperty("largest_deviation_from_glm", std::to_string(worst));
  std::printf("uniform Catmull-Rom vs glm::catmullRom: largest deviation %.3g\n", worst);
}

TEST(TranslationCurve, CentripetalAndChordalMatchTheBarryGoldmanPyramid) {
  test::Random random;
  for (auto [mode, alpha] :
       {std::pair{TranslationMode::centripetal, 0.5}, std::pair{TranslationMode::chordal, 1.0},
        std::pair{TranslationMode::catmull_rom, 0.0}}) {
    double worst = 0;
    for (int n = 0; n < 20; ++n) {
      const auto points = random_points(random, 6);
      const Track track = track_of(points);
      const TranslationCurve curve(track, mode);
      for (std::size_t i = 0; i + 1 < points.size(); ++i) {
        const auto q = neighbourhood(track, i);
        for (double u = 0.05; u < 1; u += 0.1) {
          const double d =
              length(curve.position(i, u) - barry_goldman(q[0], q[1], q[2], q[3], alpha, u));
          worst = std::fmax(worst, d);
          EXPECT_LT(d, 1e-11) << "alpha " << alpha << " segment " << i << " u " << u;
        }
      }
    }
    std::printf("alpha %.1f vs Barry-Goldman pyramid: largest deviation %.3g\n", alpha, worst);
  }
}

TEST(TranslationCurve, TwoKeysGiveAStraightLineAtConstantSpeed) {
  const Track track = track_of({{1, 2, 3}, {4, -2, 3}});
  for (TranslationMode mode : kAllModes) {
    const TranslationCurve curve(track, mode);
    for (double u : {0.1, 0.25, 0.5, 0.9}) {
      EXPECT_TRUE(near_vec(curve.position(0, u), lerp({1, 2, 3}, {4, -2, 3}, u), 1e-12));
    }
  }
}

TEST(TranslationCurve, CoincidentKeysGiveNoNan) {
  const Track track = track_of({{0, 0, 0}, {1, 0, 0}, {1, 0, 0}, {2, 1, 0}, {2, 1, 0}});
  for (TranslationMode mode : kAllModes) {
    const TranslationCurve curve(track, mode);
    for (std::size_t i = 0; i < curve.segment_count(); ++i) {
      for (double u = 0; u <= 1; u += 0.125) {
        const Vec3 p = curve.position(i, u), d = curve.derivative(i, u);
        EXPECT_TRUE(std::isfinite(p.x + p.y + p.z + d.x + d.y + d.z))
            << "mode " << static_cast<int>(mode) << " segment " << i << " u " << u;
      }
    }
    // Between the equal keys the non-uniform splines stay put (their knot step is 0);
    // the uniform one, whose knots ignore distance, loops out and back.
    if (mode != TranslationMode::catmull_rom) {
      EXPECT_TRUE(near_vec(curve.position(1, 0.5), {1, 0, 0}, 1e-12));
    }
  }
}

TEST(TranslationCurve, IsSmoothAtInteriorKeys) {
  test::Random random;
  const auto points = random_points(random, 6);
  const Track track = track_of(points);
  for (TranslationMode mode : kSplineModes) {
    const TranslationCurve curve(track, mode);
    for (std::size_t i = 1; i + 1 < points.size(); ++i) {
      const Vec3 left = curve.derivative(i - 1, 1), right = curve.derivative(i, 0);
      // The same direction (G1) for every alpha; the same vector (C1 in u) for the
      // uniform spline, whose segments all have knot length 1.
      EXPECT_NEAR(dot(left, right) / (length(left) * length(right)), 1, 1e-12);
      if (mode == TranslationMode::catmull_rom) {
        EXPECT_TRUE(near_vec(left, right, 1e-12));
      }
    }
  }
  // Linear is not smooth: the reason for the splines.
  const TranslationCurve linear(track, TranslationMode::linear);
  EXPECT_FALSE(near_vec(linear.derivative(0, 1), linear.derivative(1, 0), 1e-3));
}

TEST(TranslationCurve, DerivativeMatchesFiniteDifferences) {
  test::Random random;
  const Track track = track_of(random_points(random, 5));
  for (TranslationMode mode : kAllModes) {
    const TranslationCurve curve(track, mode);
    constexpr double h = 1e-6;
    for (double u : {0.2, 0.5, 0.7}) {
      const Vec3 numeric = (curve.position(1, u + h) - curve.position(1, u - h)) * (0.5 / h);
      EXPECT_TRUE(near_vec(curve.derivative(1, u), numeric, 1e-6));
    }
  }
}

TEST(TranslationCurve, EndTangentsComeFromTheReflectedPhantoms) {
  // Phantom p_-1 = 2 p0 - p1 makes the uniform tangent at p0 (p1 - p_-1) / 2 = p1 - p0.
  const Track track = track_of({{0, 0, 0}, {2, 0, 0}, {2, 2, 0}});
  const TranslationCurve curve(track, TranslationMode::catmull_rom);
  EXPECT_TRUE(near_vec(curve.derivative(0, 0), {2, 0, 0}, 1e-12));
  EXPECT_TRUE(near_vec(curve.derivative(1, 1), {0, 2, 0}, 1e-12));
}

}  // namespace
}  // namespace keyframe
