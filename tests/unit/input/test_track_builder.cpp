// The track rules (src/input/track_builder.cpp) and the conversion to quaternions.
#include <string>

#include "keyframe/input/track.hpp"
#include "test_support.hpp"

namespace keyframe {
namespace {

using test::same_rotation;

struct Built {
  std::optional<Track> track;
  Diagnostics diagnostics{"anim.key"};
  std::string first_error() const {
    return diagnostics.items().empty() ? "" : diagnostics.format(diagnostics.items().front());
  }
};

Built build(const std::string& text, TrackOptions options = {}) {
  Built b;
  const RawKeyframes raw = parse_keyframes(text, b.diagnostics);
  EXPECT_FALSE(b.diagnostics.has_errors()) << "the test text must parse";
  b.track = build_track(raw, options, b.diagnostics);
  return b;
}

TEST(Validate, NoKeys) {
  const Built b = build("# nothing but a comment\n");
  EXPECT_FALSE(b.track);
  EXPECT_EQ(b.first_error(),
            "anim.key:1:1: error: no keyframes, only blank lines and comments: expected lines of "
            "'t, x, y, z, xa, ya, za, theta'");
}

TEST(Validate, TimesAndCoordinatesWithinABillion) {
  EXPECT_TRUE(build("-1e9, 1e9,-1e9,1e9, 0,1,0, -1e9\n1e9, 0,0,0, 1e300,0,0, 1e9\n").track);
  const Built b = build("0, 1e9,-1.5e9,0, 0,1,0, 0\n2e9, 0,0,0, 0,1,0, 1e300\n");
  EXPECT_FALSE(b.track);
  ASSERT_EQ(b.diagnostics.error_count(), 3u);
  EXPECT_EQ(b.diagnostics.format(b.diagnostics.items()[0]),
            "anim.key:1:8: error: y is -1500000000: coordinates must be within -1e9 and 1e9");
  EXPECT_EQ(b.diagnostics.format(b.diagnostics.items()[1]),
            "anim.key:2:1: error: t is 2000000000: times must be within -1e9 and 1e9");
  EXPECT_EQ(b.diagnostics.format(b.diagnostics.items()[2]),
            "anim.key:2:20: error: theta is 1e+300: angles must be within -1e9 and 1e9");
  // In radians too: 1e308 radians once overflowed the turn in a warning (found by the
  // fuzzer).
  TrackOptions radians;
  radians.angle_unit = AngleUnit::radians;
  EXPECT_FALSE(build("0, 0,0,0, 0,0,1, 1e308\n1, 0,0,0, 0,0,1, -20\n", radians).track);
}

TEST(Validate, SpinsTurnAThousandTimesAtMost) {
  TrackOptions spins;
  spins.spins = true;
  EXPECT_TRUE(build("0, 0,0,0, 0,1,0, 0\n1, 0,0,0, 0,1,0, 360000\n", spins).track);
  const Built b =
      build("0, 0,0,0, 0,1,0, 0\n1, 0,0,0, 0,1,0, 360000.5\n2, 0,0,0, 0,1,0, 1e9\n", spins);
  EXPECT_FALSE(b.track);
  ASSERT_EQ(b.diagnostics.error_count(), 2u);
  EXPECT_EQ(b.first_error(),
            "anim.key:2:18: error: the keys on lines 1 and 2 are 1000.001389 turns apart: with "
            "--spins, at most 1000 turns between two keys");
  // Without --spins the same keys are only orientations: no limit but kMaxMagnitude.
  EXPECT_TRUE(build("0, 0,0,0, 0,1,0, 0\n1, 0,0,0, 0,1,0, 1e9\n").track);
}

TEST(Validate, TimesMustIncreaseAndTheMessageNamesBothLines) {
  const Built b = build("0, 0,0,0, 0,1,0, 0\n# gap\n  2, 0,0,0, 0,1,0, 0\n1.5, 0,0,0, 0,1,0, 0\n");
  EXPECT_FALSE(b.track);
  EXPECT_EQ(b.first_error(),
            "anim.key:4:1: error: time 1.5 is not after the time 2 of the key on line 3: key "
            "times must increase");
  const Built same = build("1, 0,0,0, 0,1,0, 0\n1, 0,0,0, 0,1,0, 0\n");
  EXPECT_EQ(same.first_error(),
            "anim.key:2:1: error: time 1 is not after the time 1 of the key on line 1: key "
            "times must increase");
}

TEST(Validate, ZeroAxisOnlyWithoutRotation) {
  const Built bad = build("0, 0,0,0,  0, 0, 0, 45\n");
  EXPECT_FALSE(bad.track);
  EXPECT_EQ(bad.first_error(),
            "anim.key:1:12: error: rotation axis is (0, 0, 0) but theta is 45: give a direction "
            "for the axis, or theta 0 for no rotation");
  const Built good = build("0, 0,0,0, 0,0,0, 0\n");
  ASSERT_TRUE(good.track);
  EXPECT_TRUE(same_rotation(good.track->orientation(0), Quat{}));
}

TEST(Validate, ReportsEveryBrokenRule) {
  const Built b = build("1, 0,0,0, 0,0,0, 5\n0, 0,0,0, 0,1,0, 0\n");
  EXPECT_EQ(b.diagnostics.error_count(), 2u);
}

TEST(Validate, NormalisesTheAxisWhateverItsLength) {
  const Quat expected = quat_from_axis_angle({0, 0.6, 0.8}, degrees_to_radians(50));
  for (const char* text : {"0, 0,0,0, 0,3,4, 50\n", "0, 0,0,0, 0,3e-300,4e-300, 50\n",
                           "0, 0,0,0, 0,3e300,4e300, 50\n"}) {
    const Built b = build(text);
    ASSERT_TRUE(b.track) << text;
    EXPECT_TRUE(same_rotation(b.track->orientation(0), expected)) << text;
    EXPECT_NEAR(length(b.track->orientation(0)), 1, test::kUnitTolerance);
  }
  // Subnormal components, whose reciprocals overflow (found by the fuzzer).
  for (const char* text : {"0, 0,0,0, 0,1.5e-323,0, 50\n", "0, 0,0,0, 0,4.9e-324,4.9e-324, 50\n"}) {
    const Built b = build(text);
    ASSERT_TRUE(b.track) << text;
    EXPECT_TRUE(std::isfinite(b.track->orientation(0).w)) << text;
    EXPECT_NEAR(length(b.track->orientation(0)), 1, test::kUnitTolerance) << text;
  }
  EXPECT_TRUE(same_rotation(build("0, 0,0,0, 0,1.5e-323,0, 50\n").track->orientation(0),
                            quat_from_axis_angle({0, 1, 0}, degrees_to_radians(50))));
}

TEST(Validate, DegreesByDefaultRadiansOnRequest) {
  const Built degrees = build("0, 0,0,0, 0,1,0, 90\n");
  const Built radians = build("0, 0,0,0, 0,1,0, 1.5707963267948966\n", {AngleUnit::radians});
  const Quat expected{std::sqrt(0.5), 0, std::sqrt(0.5), 0};
  EXPECT_TRUE(same_rotation(degrees.track->orientation(0), expected));
  EXPECT_TRUE(same_rotation(radians.track->orientation(0), expected));
}

TEST(Validate, HugeAnglesKeepTheirPrecision) {
  // 1e9 degrees is 2777777 whole turns and 280 degrees; 1e9 mod 720 = 640 exactly.
  const Built b = build("0, 0,0,0, 1,0,0, 1e9\n");
  EXPECT_TRUE(same_rotation(b.track->orientation(0),
                            quat_from_axis_angle({1, 0, 0}, degrees_to_radians(640))));
  EXPECT_TRUE(same_rotation(b.track->orientation(0),
                            quat_from_axis_angle({1, 0, 0}, degrees_to_radians(-80))));
}

TEST(Validate, KeepsTimesAndPositions) {
  const Built b = build("0.5, 1,2,3, 0,1,0, 0\n2, -1,-2,-3, 0,1,0, 0\n");
  ASSERT_TRUE(b.track);
  EXPECT_EQ(b.track->size(), 2u);
  EXPECT_EQ(b.track->start_time(), 0.5);
  EXPECT_EQ(b.track->end_time(), 2);
  EXPECT_EQ(b.track->position(1).y, -2);
}

}  // namespace
}  // namespace keyframe
