// A keyed camera path: the keyframe syntax and rules with four fields, through every
// key at its time, held outside them.
#include <string>

#include "keyframe/camera/camera_path.hpp"
#include "keyframe/input/camera_keys.hpp"
#include "track_support.hpp"

namespace keyframe {
namespace {

using test::near_vec;

std::optional<CameraPath> path_from(const std::string& text, Diagnostics& diagnostics,
                                    TranslationMode mode = TranslationMode::linear) {
  const RawKeyframes raw = parse_camera_keys(text, diagnostics);
  if (diagnostics.has_errors()) return std::nullopt;
  return build_camera_path(raw, mode, diagnostics);
}

std::string first_message(const Diagnostics& diagnostics) {
  return diagnostics.items().empty() ? "" : diagnostics.format(diagnostics.items().front());
}

TEST(CameraPath, ReadsTheKeyframeSyntaxWithFourFields) {
  Diagnostics diagnostics("cam.txt");
  const auto path =
      path_from("\xEF\xBB\xBF# t, x, y, z\r\n0, 1 2 3\r\n\r\n2,4,5,6 # later\n", diagnostics);
  ASSERT_TRUE(path.has_value()) << first_message(diagnostics);
  EXPECT_EQ(path->keys().size(), 2u);
  EXPECT_TRUE(near_vec(path->position(1), {2.5, 3.5, 4.5}, 1e-12));
}

TEST(CameraPath, ReportsErrorsWithLineAndColumn) {
  const std::pair<const char*, const char*> cases[] = {
      {"0, 1, 2\n",
       "cam.txt:1:8: error: too few fields: found 3 numbers, expected 4 (t, x, y, z); z is "
       "missing"},
      {"0, 1, 2, 3, 4\n",
       "cam.txt:1:13: error: too many fields: a camera key is t, x, y, z, and '4' is a 5th"},
      {"0, 1, 2, 3\n0, 1, 2, 3\n",
       "cam.txt:2:1: error: time 0 is not after the time 0 of the key on line 1"},
      {"0, 1, x, 3\n", "cam.txt:1:7: error: expected a number for y, found 'x'"},
      {"0, 1, 2e10, 3\n",
       "cam.txt:1:7: error: y is 2e+10: coordinates must be within -1e9 and 1e9"},
      {"", "cam.txt:1:1: error: the camera path is empty: expected lines of 't, x, y, z'"},
      {"# nothing\n", "cam.txt:1:1: error: no camera keys, only blank lines and comments"},
  };
  for (const auto& [text, expected] : cases) {
    Diagnostics diagnostics("cam.txt");
    EXPECT_FALSE(path_from(text, diagnostics).has_value()) << text;
    EXPECT_EQ(first_message(diagnostics).substr(0, std::string(expected).size()), expected);
  }
}

TEST(CameraPath, PassesThroughEveryKeyAtItsTimeAndHoldsOutside) {
  const std::string text = "1, 0,0,0\n2, 4,0,0\n4, 4,3,0\n4.5, -1,2,7\n";
  for (TranslationMode mode : {TranslationMode::linear, TranslationMode::catmull_rom,
                               TranslationMode::centripetal, TranslationMode::chordal}) {
    Diagnostics diagnostics("cam.txt");
    const auto path = path_from(text, diagnostics, mode);
    ASSERT_TRUE(path.has_value());
    const Vec3 keys[] = {{0, 0, 0}, {4, 0, 0}, {4, 3, 0}, {-1, 2, 7}};
    const double times[] = {1, 2, 4, 4.5};
    for (int k = 0; k < 4; ++k) EXPECT_TRUE(near_vec(path->position(times[k]), keys[k], 1e-12));
    EXPECT_TRUE(near_vec(path->position(-5), keys[0], 0));
    EXPECT_TRUE(near_vec(path->position(9), keys[3], 0));
  }
  Diagnostics diagnostics("cam.txt");
  const auto linear = path_from(text, diagnostics);
  EXPECT_TRUE(near_vec(linear->position(3), {4, 1.5, 0}, 1e-12));  // u linear in t
}

// Between keys the --translation curve: the uniform Catmull-Rom spline, written out
// here, through the keys 1 and 2 with the neighbours 0 and 3.
TEST(CameraPath, FollowsTheTranslationCurveBetweenKeys) {
  const Vec3 p0{0, 0, 0}, p1{4, 0, 0}, p2{4, 3, 0}, p3{-1, 2, 7};
  Diagnostics diagnostics("cam.txt");
  const auto path = path_from("0, 0,0,0\n1, 4,0,0\n2, 4,3,0\n3, -1,2,7\n", diagnostics,
                              TranslationMode::catmull_rom);
  ASSERT_TRUE(path.has_value());
  for (double u : {0.25, 0.5, 0.8}) {
    const Vec3 expected = (p1 * 2 + (p2 - p0) * u + (p0 * 2 - p1 * 5 + p2 * 4 - p3) * (u * u) +
                           (p1 * 3 - p0 - p2 * 3 + p3) * (u * u * u)) *
                          0.5;
    EXPECT_TRUE(near_vec(path->position(1 + u), expected, 1e-12)) << u;
  }
}

TEST(CameraPath, OneKeyStandsStill) {
  Diagnostics diagnostics("cam.txt");
  const auto path = path_from("3, 1,2,3\n", diagnostics);
  ASSERT_TRUE(path.has_value());
  for (double t : {-1.0, 3.0, 10.0}) EXPECT_TRUE(near_vec(path->position(t), {1, 2, 3}, 0));
}

TEST(CameraPath, AKeyInsideTheObjectIsAnErrorAtItsLine) {
  const Track track = test::track_from("0, 0,0,0, 0,1,0,0\n2, 4,0,0, 0,1,0,0\n");
  const Interpolator object(track, {});
  Diagnostics diagnostics("cam.txt");
  const std::string text =
      "0, 0,0,-5\n# the object is at (2, 0, 0) at t = 1\n1, 2.5,0,0\n2, 4,0,-5\n";
  const RawKeyframes raw = parse_camera_keys(text, diagnostics);
  const auto path = build_camera_path(raw, TranslationMode::linear, diagnostics);
  ASSERT_TRUE(path.has_value());
  check_camera_keys_clear(raw, *path, object, 1, diagnostics);
  ASSERT_EQ(diagnostics.error_count(), 1u);
  EXPECT_EQ(first_message(diagnostics),
            "cam.txt:3:4: error: the camera key at t = 1 s is 0.5 from the object's origin, inside "
            "its bounding sphere of radius 1 (--object-radius): the camera would be inside the "
            "object");
}

}  // namespace
}  // namespace keyframe
