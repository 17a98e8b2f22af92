// The viewer's animation (view/viewed_animation.hpp) and its camera's projection
// (view/view_projection.hpp): the views are the batch run's, asked for in any order,
// and the lens frames the object as POV-Ray's would.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <random>
#include <sstream>
#include <string>
#include <vector>

#include "keyframe/gltf/glider_mesh.hpp"
#include "keyframe/load/planned_animation.hpp"
#include "keyframe/output/trail_writer.hpp"
#include "keyframe/view/view_projection.hpp"
#include "keyframe/view/viewed_animation.hpp"
#include "temp_folder.hpp"

namespace keyframe::view {
namespace {

class Viewed : public test::TempFolderTest {
 protected:
  std::unique_ptr<ViewedAnimation> load(const std::string& keys, CameraMode mode,
                                        Vec3 direction = {0.45, 0.3, -1.0}) {
    const std::string file = path("a.key");
    std::ofstream(file) << keys;
    AnimationOptions options;
    options.template_path = KEYFRAME_SOURCE_DIR "/templates/default.inc";
    options.input_path = file;
    options.fps = 12;
    options.camera.mode = mode;
    options.camera.direction = direction;
    options.interpolation.translation = TranslationMode::catmull_rom;
    std::ostringstream messages;
    auto plan = load_animation(options, messages);
    EXPECT_TRUE(plan) << messages.str();
    if (!plan) return nullptr;
    // The batch run's views, in its order, from a planner of its own.
    CameraPlanner planner = *plan->camera;
    Sampler sampler(*plan->objects.front().interpolator);
    for (std::uint64_t i = 0; i < plan->timing.count; ++i) {
      const double t = plan->timing.time(i);
      batch_.push_back(planner.view(t, {sampler.position(t)}));
      batch_states_.push_back(planner.sky_state());
    }
    batch_planner_ = std::make_unique<CameraPlanner>(*plan->camera);
    return std::make_unique<ViewedAnimation>(std::move(plan),
                                             std::vector<ObjectShape>{{glider_mesh(1), false}});
  }
  std::vector<CameraView> batch_;
  std::vector<SkyKeeper> batch_states_;
  std::unique_ptr<CameraPlanner> batch_planner_;
};

void expect_same(const CameraView& a, const CameraView& b, const std::string& where) {
  for (const auto& [x, y] : {std::pair{a.location, b.location}, std::pair{a.look_at, b.look_at},
                             std::pair{a.sky, b.sky}}) {
    EXPECT_EQ(x.x, y.x) << where;
    EXPECT_EQ(x.y, y.y) << where;
    EXPECT_EQ(x.z, y.z) << where;
  }
  EXPECT_EQ(a.angle_degrees, b.angle_degrees) << where;
}

constexpr const char* kOverhead =
    "0, -6,0.5,0, 0,1,0, 0\n1, -1,7,0, 0,0,1, 60\n2, 1,7.5,0.5, 0,0,1, 120\n3, 6,0.5,1, 1,0,0, "
    "30\n";
// Seen from almost straight above: the view is near vertical, where the sky is
// carried from frame to frame (camera_sky.hpp), so every view depends on the ones
// before it.
constexpr Vec3 kFromAbove{0.05, 1, 0.02};

TEST_F(Viewed, AFramesViewIsTheBatchRunsInAnyOrder) {
  auto animation = load(kOverhead, CameraMode::frame, kFromAbove);
  ASSERT_TRUE(animation);
  std::vector<std::uint64_t> order(batch_.size());
  for (std::uint64_t i = 0; i < order.size(); ++i) order[i] = i;
  std::shuffle(order.begin(), order.end(), std::mt19937(7));
  // The sky is not world up everywhere here, or the test would not test the order.
  bool rolled = false;
  for (const CameraView& v : batch_) rolled = rolled || std::abs(v.sky.y - 1) > 1e-6;
  EXPECT_TRUE(rolled);
  for (std::uint64_t i : order) {
    expect_same(animation->camera(animation->timing().time(i)), batch_[i],
                "frame " + std::to_string(i));
  }
}

TEST_F(Viewed, BetweenFramesTheViewIsTheOneAfterTheFrameBefore) {
  auto animation = load(kOverhead, CameraMode::frame, kFromAbove);
  ASSERT_TRUE(animation);
  const FrameTiming& timing = animation->timing();
  std::mt19937 random(3);
  for (int n = 0; n < 60; ++n) {
    const std::uint64_t i = random() % (timing.count - 1);
    const double t = timing.time(i) + 0.37 / timing.fps;
    batch_planner_->restore_sky_state(batch_states_[i]);
    Sampler sampler(*animation->plan().objects.front().interpolator);
    expect_same(animation->camera(t), batch_planner_->view(t, {sampler.position(t)}),
                "after frame " + std::to_string(i));
  }
}

// The object's sphere fills --framing of the image's height (framing.hpp), and its
// centre is the image's: POV-Ray's lens at the planner's angle, as the viewer builds
// it. The sphere at distance D, radius R, is a circle of angular radius asin(R / D) on
// the view's axis; in an image of height h, tan(asin(R / D)) / tan(half the vertical
// field) of h / 2.
TEST_F(Viewed, TheLensFramesTheObjectAsPlanned) {
  auto animation = load(kOverhead, CameraMode::frame);
  ASSERT_TRUE(animation);
  const int width = 640, height = 480;
  for (double t : {0.0, 0.7, 1.5, 2.9}) {
    const CameraView view = animation->camera(t);
    const Projection p = projection(view, 4.0 / 3, 4.0 / 3);
    const Vec3 object = animation->pose(0, t).position;
    const auto centre = image_point(p, object, width, height);
    ASSERT_TRUE(centre);
    EXPECT_NEAR(centre->x, width / 2.0, 1e-9);
    EXPECT_NEAR(centre->y, height / 2.0, 1e-9);
    const double d = length(object - view.location);
    const double diameter = std::tan(std::asin(1.0 / d)) / p.tan_half_height * height;
    EXPECT_NEAR(diameter / height, 0.4, 1e-9) << "t " << t;
    // Up in the world is up in the image (no roll in `frame`'s level views).
    const auto above = image_point(p, object + p.up * 0.1, width, height);
    ASSERT_TRUE(above);
    EXPECT_LT(above->y, centre->y);
    const auto right = image_point(p, object + p.right * 0.1, width, height);
    ASSERT_TRUE(right);
    EXPECT_GT(right->x, centre->x);
  }
}

// The trail is --trail's: points on the path at the times the trail include samples
// (every frame, or evenly spaced, and every key's), so the object moves along it and
// it passes through every key.
TEST_F(Viewed, TheTrailIsThePathAtTheTrailIncludesTimes) {
  auto animation = load(kOverhead, CameraMode::frame);
  ASSERT_TRUE(animation);
  const std::vector<double>& times = animation->trail_times(0);
  const std::vector<Vec3>& points = animation->trail_points(0);
  EXPECT_EQ(times, trail_times(key_passing_times(*animation->plan().objects.front().interpolator),
                               animation->timing()));
  ASSERT_EQ(points.size(), times.size());
  for (std::size_t i = 0; i < times.size(); ++i) {
    const Vec3 p = animation->pose(0, times[i]).position;
    EXPECT_EQ(points[i].x, p.x) << "point " << i << " at " << times[i] << " s";
    EXPECT_EQ(points[i].y, p.y) << "point " << i;
    EXPECT_EQ(points[i].z, p.z) << "point " << i;
  }
  for (const Vec3 key : animation->key_positions(0)) {
    double nearest = 1e300;
    for (const Vec3 p : points) nearest = std::min(nearest, length(p - key));
    EXPECT_LT(nearest, 1e-9) << "key at " << key.x << ", " << key.y << ", " << key.z;
  }
}

// The ground's rule is the template's (templates/default.inc): KF_Ground_Y below the
// path and the camera, and squares the finest as large as the object or twice the
// largest step a frame, whichever is larger. The step is measured here from the
// frames' positions, not taken from the plan.
TEST_F(Viewed, TheGroundIsTheTemplatesForFastAndSlowPaths) {
  for (const char* keys : {kOverhead, "0, 0,0,0, 0,1,0, 0\n2, 0.2,0.1,0, 0,1,0, 0\n"}) {
    auto animation = load(keys, CameraMode::frame);
    ASSERT_TRUE(animation);
    const FrameTiming& timing = animation->timing();
    double step = 0;
    for (std::uint64_t i = 1; i < timing.count; ++i) {
      step = std::max(step, length(animation->pose(0, timing.time(i)).position -
                                   animation->pose(0, timing.time(i - 1)).position));
    }
    const SceneSettings& scene = animation->plan().scene;
    const double r = scene.object_radius;
    const GroundRule ground = animation->ground();
    // The first path's step decides, the second's object does.
    if (keys == kOverhead) {
      EXPECT_GT(2 * step, r);
    } else {
      EXPECT_LT(2 * step, r);
    }
    EXPECT_NEAR(ground.finest, std::max(r, 2 * step), 1e-12 * ground.finest) << keys;
    EXPECT_DOUBLE_EQ(ground.y, std::min(scene.path.min.y - 1.05 * r, scene.camera_min.y - 0.1 * r));
    EXPECT_LT(ground.y, scene.path.min.y - r);
  }
}

// POV-Ray's axes: right = sky x direction, which for a camera looking along +z with
// the sky +y is +x (a left-handed frame), and `angle` spans the width.
TEST(ViewProjection, IsPovRaysCamera) {
  CameraView view;
  view.location = {0, 0, -5};
  view.look_at = {0, 0, 0};
  view.sky = {0, 1, 0};
  view.angle_degrees = 90;
  const Projection p = projection(view, 2.0, 2.0);
  EXPECT_NEAR(p.right.x, 1, 1e-15);
  EXPECT_NEAR(p.up.y, 1, 1e-15);
  EXPECT_NEAR(p.tan_half_width, 1, 1e-15);
  EXPECT_NEAR(p.tan_half_height, 0.5, 1e-15);
  // x = 5 at depth 5 is the right edge (tan 45 degrees = 1).
  const auto edge = image_point(p, {5, 0, 0}, 200, 100);
  ASSERT_TRUE(edge);
  EXPECT_NEAR(edge->x, 200, 1e-9);
  EXPECT_NEAR(edge->y, 50, 1e-9);
  EXPECT_FALSE(image_point(p, {0, 0, -6}, 200, 100));
}

// A window of another shape keeps the vertical field of view: the object keeps its
// share of the height.
TEST(ViewProjection, AWiderWindowKeepsTheHeight) {
  CameraView view;
  view.location = {1, 2, -7};
  view.look_at = {0.5, 0, 1};
  view.sky = {0, 1, 0};
  view.angle_degrees = 38;
  const Projection planned = projection(view, 4.0 / 3, 4.0 / 3);
  const Projection wide = projection(view, 4.0 / 3, 16.0 / 9);
  EXPECT_DOUBLE_EQ(planned.tan_half_height, wide.tan_half_height);
  EXPECT_DOUBLE_EQ(wide.tan_half_width, wide.tan_half_height * 16 / 9);
}

}  // namespace
}  // namespace keyframe::view
