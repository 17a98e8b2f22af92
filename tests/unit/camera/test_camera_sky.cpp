// The sky: world up where it means something, carried over where it does not, and
// never a flip.
#include <cmath>

#include "keyframe/camera/camera_sky.hpp"
#include "test_support.hpp"

namespace keyframe {
namespace {

using test::near_vec;

Vec3 unit(Vec3 v) { return v * (1 / length(v)); }

// The up direction POV-Ray builds from a sky and a view: perpendicular to the view,
// in the plane of the two.
Vec3 screen_up(Vec3 sky, Vec3 view) {
  const Vec3 w = unit(view);
  return unit(sky - w * dot(sky, w));
}

double angle_between(Vec3 a, Vec3 b) { return std::atan2(length(cross(a, b)), dot(a, b)); }

TEST(SkyKeeper, IsWorldUpForViewsFarFromVertical) {
  SkyKeeper sky;
  for (int i = 0; i < 100; ++i) {
    const double a = i * 0.1;
    const Vec3 location{10 * std::cos(a), 3 + std::sin(a), 10 * std::sin(a)};
    EXPECT_TRUE(near_vec(sky.next(i / 30.0, location, {0, 0, 0}), {0, 1, 0}, 0)) << i;
  }
}

// The zone boundary is 30 degrees from vertical: a view 35 degrees from it is level,
// one 20 degrees from it carries its up vector instead (here, from the start, world up
// made perpendicular to the view).
TEST(SkyKeeper, WorldUpFromThirtyDegreesOffVertical) {
  for (const auto& [degrees, level] : {std::pair{35.0, true}, std::pair{20.0, false}}) {
    SkyKeeper sky;
    const double a = degrees_to_radians(degrees);
    const Vec3 location{10 * std::sin(a), 10 * std::cos(a), 0};
    const Vec3 up = sky.next(0, location, {0, 0, 0});
    if (level) {
      EXPECT_TRUE(near_vec(up, {0, 1, 0}, 0)) << degrees;
    } else {
      EXPECT_TRUE(near_vec(up, {-std::cos(a), std::sin(a), 0}, 1e-12)) << degrees;
    }
  }
}

TEST(SkyKeeper, StraightDownStartsFromPlusZ) {
  SkyKeeper sky;
  const Vec3 up = sky.next(0, {0, 10, 0}, {0, 0, 0});
  EXPECT_TRUE(near_vec(up, {0, 0, 1}, 1e-12));
}

// A camera that passes over the object: world up would spin the image half round
// in a frame or two; the carried sky turns it smoothly, then levels it again.
TEST(SkyKeeper, NeverFlipsOverTheTop) {
  SkyKeeper sky;
  const double fps = 30;
  Vec3 previous;
  double largest_turn = 0;
  Vec3 last_up;
  for (int i = 0; i <= 300; ++i) {
    const double a = kPi * i / 150;  // one arc from the front over the top to the back
    const Vec3 location{0.05 * std::cos(3 * a), 10 * std::sin(a / 2 + 0.1),
                        -10 * std::cos(a / 2 + 0.1)};
    const Vec3 view = Vec3{0, 0, 0} - location;
    const Vec3 up = screen_up(sky.next(i / fps, location, {0, 0, 0}), view);
    if (i > 0) largest_turn = std::fmax(largest_turn, angle_between(up, previous));
    previous = up;
    last_up = up;
  }
  // The arc turns the view by about 1.2 degrees a frame; the up vector may roll on
  // top of that at kSkyRollRate (2 degrees a frame).
  EXPECT_LT(largest_turn, degrees_to_radians(4));
  // And it ends level: world up on screen again.
  EXPECT_GT(last_up.y, 0.5);
}

TEST(SkyKeeper, RollsBackToLevelAtABoundedRate) {
  SkyKeeper sky;
  const double fps = 30;
  // Start looking straight down with +z up, then swing out to a level view from the
  // side: the carried up is then rolled, and rolls back.
  sky.next(0, {0, 10, 0}, {0, 0, 0});
  Vec3 previous = Vec3{0, 0, 1};
  double largest_roll = 0;
  for (int i = 1; i <= 120; ++i) {
    const double a = std::fmin(1.0, i / 30.0) * degrees_to_radians(70);
    const Vec3 location{10 * std::sin(a), 10 * std::cos(a), 0};
    const Vec3 view = Vec3{0, 0, 0} - location;
    const Vec3 up = screen_up(sky.next(i / fps, location, {0, 0, 0}), view);
    if (i > 31) largest_roll = std::fmax(largest_roll, angle_between(up, previous));
    previous = up;
  }
  EXPECT_LE(largest_roll, kSkyRollRate / fps * (1 + 1e-9));
  EXPECT_GT(previous.y, 0.99 * std::sin(degrees_to_radians(70)));  // level by the end
}

}  // namespace
}  // namespace keyframe
