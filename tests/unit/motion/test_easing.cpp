// Timing curves: the CSS curves against published values and their own definition,
// monotone tables, and every parse error.
#include <string>
#include <utility>

#include "keyframe/motion/easing.hpp"
#include "test_support.hpp"

namespace keyframe {
namespace {

Ease spec(const std::string& text) {
  std::string error;
  const auto ease = parse_ease_spec(text, error);
  EXPECT_TRUE(ease.has_value()) << text << ": " << error;
  return ease ? make_ease(*ease) : Ease();
}

std::string spec_error(const std::string& text) {
  std::string error;
  EXPECT_FALSE(parse_ease_spec(text, error).has_value()) << text;
  return error;
}

double bezier(double p1, double p2, double s) {
  return 3 * (1 - s) * (1 - s) * s * p1 + 3 * (1 - s) * s * s * p2 + s * s * s;
}

// The definition itself, without any solver: the point (x(s), y(s)) is on the curve.
TEST(Ease, KeywordsAreTheCssCurves) {
  const struct {
    const char* name;
    double x1, y1, x2, y2;
  } keywords[] = {{"ease", 0.25, 0.1, 0.25, 1.0},
                  {"ease-in", 0.42, 0.0, 1.0, 1.0},
                  {"ease-out", 0.0, 0.0, 0.58, 1.0},
                  {"ease-in-out", 0.42, 0.0, 0.58, 1.0}};
  for (const auto& k : keywords) {
    const Ease ease = spec(k.name);
    for (double s = 0; s <= 1; s += 1.0 / 64) {
      EXPECT_NEAR(ease(bezier(k.x1, k.x2, s)), bezier(k.y1, k.y2, s), 1e-9) << k.name << " s " << s;
    }
  }
}

// Published by Chromium's gfx::CubicBezier tests (to 1.5e-4, as there).
TEST(Ease, MatchesPublishedCubicBezierValues) {
  const Ease basic = Ease::cubic_bezier(0.25, 0.0, 0.75, 1.0);
  const double x[] = {0.05, 0.1, 0.15, 0.2, 0.25, 0.3, 0.35, 0.4, 0.45,
                      0.5,  0.6, 0.65, 0.7, 0.75, 0.8, 0.85, 0.9, 0.95};
  const double y[] = {0.01136, 0.03978, 0.079780, 0.12803, 0.18235, 0.24115,
                      0.30323, 0.36761, 0.43345,  0.5,     0.63238, 0.69676,
                      0.75884, 0.81764, 0.87196,  0.92021, 0.96021, 0.98863};
  double worst = 0;
  for (int i = 0; i < 18; ++i) {
    EXPECT_NEAR(basic(x[i]), y[i], 1.5e-4) << "x " << x[i];
    worst = std::fmax(worst, std::fabs(basic(x[i]) - y[i]));
  }
  std::printf(
      "cubic-bezier(0.25, 0, 0.75, 1) vs Chromium's published values: largest deviation %.3g\n",
      worst);
  EXPECT_DOUBLE_EQ(Ease::cubic_bezier(0.5, 1.0, 0.5, 1.0)(0.5), 0.875);
  EXPECT_DOUBLE_EQ(Ease::cubic_bezier(0.5, 2.0, 0.5, 2.0)(0.5), 1.625);     // overshoot
  EXPECT_DOUBLE_EQ(Ease::cubic_bezier(0.5, -1.0, 0.5, -1.0)(0.5), -0.625);  // undershoot
  // y outside [0, 1] (Chromium's UnclampedYValues).
  const Ease unclamped = Ease::cubic_bezier(0.5, -1.0, 0.5, 2.0);
  EXPECT_NEAR(unclamped(0.2), -0.20651, 1.5e-4);
  EXPECT_NEAR(unclamped(0.65), 1.01672, 1.5e-4);
  EXPECT_NEAR(unclamped(0.8), 1.20651, 1.5e-4);
}

TEST(Ease, EndsAreExactAndLinearIsIdentity) {
  for (const char* name : {"linear", "ease", "ease-in", "ease-out", "ease-in-out"}) {
    EXPECT_EQ(spec(name)(0), 0) << name;
    EXPECT_EQ(spec(name)(1), 1) << name;
  }
  EXPECT_TRUE(spec("linear").is_linear());
  EXPECT_EQ(spec("linear")(0.3), 0.3);
  EXPECT_NEAR(spec("ease-in-out")(0.5), 0.5, 1e-12);  // symmetric
}

TEST(Ease, CubicBezierSpecs) {
  EXPECT_DOUBLE_EQ(spec("cubic-bezier(0.5, 1, 0.5, 1)")(0.5), 0.875);
  EXPECT_DOUBLE_EQ(spec(" cubic-bezier(0.5,2,0.5,2) ")(0.5), 1.625);
  EXPECT_EQ(spec_error("cubic-bezier(1.5, 0, 0.5, 1)"),
            "x1 is 1.5, but x1 and x2 must be in [0, 1] (x must increase with time)");
  // Overshoot up to a whole segment either way, no further.
  EXPECT_DOUBLE_EQ(spec("cubic-bezier(0, -1, 1, 2)")(0), 0);
  EXPECT_EQ(spec_error("cubic-bezier(0.5, 2.5, 0.5, 1)"),
            "y1 is 2.5, but y1 and y2 must be in [-1, 2] (an ease may overshoot by one segment at "
            "most)");
  EXPECT_EQ(spec_error("cubic-bezier(0.5, 0, 0.5, -1e300)"),
            "y2 is -1e+300, but y1 and y2 must be in [-1, 2] (an ease may overshoot by one segment "
            "at most)");
  EXPECT_EQ(spec_error("cubic-bezier(0.5, 0, 0.5)"),
            "too few fields: found 3 numbers, expected 4 (x1, y1, x2, y2); y2 is missing");
  EXPECT_EQ(spec_error("cubic-bezier(0.5, a, 0.5, 1)"), "expected a number for y1, found 'a'");
  EXPECT_EQ(spec_error("slow"),
            "unknown timing 'slow': expected linear, ease, ease-in, ease-out, ease-in-out, "
            "cubic-bezier(x1, y1, x2, y2) or table:FILE");
}

std::optional<Ease> table(const std::string& text, std::string* first_error = nullptr) {
  Diagnostics diagnostics("timing.txt");
  std::optional<EaseTable> points = parse_ease_table(text, diagnostics);
  if (first_error && !diagnostics.items().empty()) {
    *first_error = diagnostics.format(diagnostics.items().front());
  }
  if (!points) return std::nullopt;
  return make_ease(std::move(*points));
}

TEST(EaseTable, PassesThroughItsPointsAndIsMonotone) {
  const auto ease = table("# slow start, quick finish\n0 0\n0.5 0.1\n0.8 0.3\n0.9, 0.9\n1 1\n");
  ASSERT_TRUE(ease);
  EXPECT_DOUBLE_EQ((*ease)(0.5), 0.1);
  EXPECT_DOUBLE_EQ((*ease)(0.8), 0.3);
  EXPECT_DOUBLE_EQ((*ease)(0.9), 0.9);
  double previous = 0;
  for (double x = 0; x <= 1; x += 1.0 / 1024) {
    const double y = (*ease)(x);
    EXPECT_GE(y, previous - 1e-15) << "x " << x;
    previous = y;
  }
}

TEST(EaseTable, FlatStretchesStayFlat) {
  const auto ease = table("0 0\n0.3 0.5\n0.7 0.5\n1 1\n");
  ASSERT_TRUE(ease);
  for (double x = 0.3; x <= 0.7; x += 0.05) EXPECT_DOUBLE_EQ((*ease)(x), 0.5);
}

// Without Fritsch-Carlson's limit, the plain tangents overshoot this step.
TEST(EaseTable, LimitsTangentsSoThatASteepStepDoesNotOvershoot) {
  const auto ease = table("0 0\n0.45 0.01\n0.55 0.99\n1 1\n");
  ASSERT_TRUE(ease);
  for (double x = 0; x <= 1; x += 1.0 / 512) {
    EXPECT_GE((*ease)(x), -1e-15);
    EXPECT_LE((*ease)(x), 1 + 1e-15);
  }
}

TEST(EaseTable, Errors) {
  std::string error;
  EXPECT_FALSE(table("0 0\n0.5 0.5\n0.5 0.6\n1 1\n", &error));
  EXPECT_EQ(error,
            "timing.txt:3:1: error: x 0.5 is not after the x 0.5 on line 2: x must increase");
  EXPECT_FALSE(table("0.1 0\n1 1\n", &error));
  EXPECT_EQ(error, "timing.txt:1:1: error: the first line of a timing table must be '0 0'");
  EXPECT_FALSE(table("0 0\n1 0.9\n", &error));
  EXPECT_EQ(error, "timing.txt:2:1: error: the last line of a timing table must be '1 1'");
  EXPECT_FALSE(table("0 0\n", &error));
  EXPECT_EQ(error,
            "timing.txt:1:1: error: a timing table needs at least two lines, '0 0' first and '1 "
            "1' last");
  EXPECT_FALSE(table("0 0\n0.5 1e300\n1 1\n", &error));
  EXPECT_EQ(error,
            "timing.txt:2:5: error: y 1e+300 is outside [-1, 2]: an ease may overshoot by one "
            "segment at most");
  EXPECT_TRUE(table("0 0\n0.3 -1\n0.6 2\n1 1\n"));
  EXPECT_FALSE(table("0 0 0\n1 1\n", &error));
  EXPECT_EQ(error,
            "timing.txt:1:5: error: too many fields: a table line is x, y, and '0' is a 3rd");
}

}  // namespace
}  // namespace keyframe

namespace keyframe {
namespace {

// The slope against a central difference of the curve itself (an independent
// derivative), inside (0, 1) and one-sided at the ends.
TEST(EaseSlope, AgreesWithDifferencesOfTheCurve) {
  const Ease curves[] = {Ease(),
                         Ease::cubic_bezier(0.25, 0.1, 0.25, 1.0),
                         Ease::cubic_bezier(0.42, 0.0, 0.58, 1.0),
                         Ease::cubic_bezier(0.3, -0.4, 0.7, 1.4),
                         Ease::cubic_bezier(0.0, 0.0, 0.58, 1.0),
                         Ease::monotone_table({0, 0.3, 0.5, 1}, {0, 0.6, 0.62, 1})};
  constexpr double h = 1e-6;           // x step of the reference difference (unitless)
  constexpr double kTolerance = 1e-6;  // in dy/dx: the difference's own error, ~h |y'''|
  for (const Ease& ease : curves) {
    for (int i = 1; i < 200; ++i) {
      const double x = i / 200.0 + 0.0013;
      if (x + h >= 1) break;
      const double reference = (ease(x + h) - ease(x - h)) / (2 * h);
      EXPECT_NEAR(ease.slope(x), reference, kTolerance * (1 + std::fabs(reference))) << x;
    }
    // One-sided at the ends, to 1e-3: where x(s) stands still, dy/dx moves as sqrt(x).
    EXPECT_NEAR(ease.slope(0), (ease(h) - ease(0)) / h, 1e-3) << "at 0";
    EXPECT_NEAR(ease.slope(1), (ease(1) - ease(1 - h)) / h, 1e-3) << "at 1";
  }
}

TEST(EaseSlope, KnownValues) {
  EXPECT_EQ(Ease().slope(0.3), 1);
  // ease-in-out starts and ends at rest: y'(0) = 3 y1 = 0 over x'(0) = 3 x1.
  const Ease in_out = Ease::cubic_bezier(0.42, 0.0, 0.58, 1.0);
  EXPECT_NEAR(in_out.slope(0), 0, 1e-12);
  EXPECT_NEAR(in_out.slope(1), 0, 1e-12);
  // ease-out's x(s) stands still at 0 (x1 = 0, y1 = 0): the secant stands in, and the
  // curve leaves at dy/dx = lim y''/x'' = (y2 - 2 y1) / (x2 - 2 x1) = 1 / 0.58.
  EXPECT_NEAR(Ease::cubic_bezier(0, 0, 0.58, 1).slope(0), 1 / 0.58, 1e-4);
  // A table's slope at its points is the limited Fritsch-Carlson tangent.
  const Ease table = Ease::monotone_table({0, 0.5, 1}, {0, 0.5, 1});
  EXPECT_NEAR(table.slope(0.5), 1, 1e-12);
  EXPECT_NEAR(table.slope(0.25), 1, 1e-12);
}

}  // namespace
}  // namespace keyframe
