// Camera placement: the object is wholly in view in every frame, in both modes.
#include <algorithm>
#include <vector>

#include "keyframe/camera.hpp"
#include "test_support.hpp"

namespace keyframe {
namespace {

PathBounds bounds_of(const std::vector<Vec3>& path) {
  PathBoundsBuilder builder;
  for (Vec3 p : path) builder.add_to_box(p);
  builder.finish_box();
  for (Vec3 p : path) builder.add_to_radius(p);
  return builder.bounds();
}

double angle_between(Vec3 a, Vec3 b) { return std::atan2(length(cross(a, b)), dot(a, b)); }

// The half angle of the cone inscribed in the image frustum.
double half_cone(const CameraRig& rig, const CameraSettings& settings) {
  const double half_vertical = degrees_to_radians(settings.vertical_fov_degrees) / 2;
  const double half_horizontal = degrees_to_radians(rig.horizontal_fov_degrees) / 2;
  return std::min(half_vertical, half_horizontal);
}

// Largest angle from the view axis at which any part of an object of radius r at p is seen.
double object_extent_angle(const CameraRig& rig, Vec3 look_at, Vec3 p, double r) {
  const Vec3 to_object = p - rig.location;
  return angle_between(look_at - rig.location, to_object) + std::asin(r / length(to_object));
}

void expect_object_always_in_view(const std::vector<Vec3>& path, CameraSettings settings) {
  const PathBounds bounds = bounds_of(path);
  const CameraRig rig = place_camera(bounds, settings);
  const double limit = half_cone(rig, settings);
  for (Vec3 p : path) {
    const Vec3 look_at = camera_look_at(settings, bounds, p);
    EXPECT_LT(object_extent_angle(rig, look_at, p, settings.object_radius), limit)
        << "object at <" << p.x << ", " << p.y << ", " << p.z << ">";
  }
}

TEST(Camera, KeepsTheObjectInViewForRandomPaths) {
  test::Random random;
  for (int n = 0; n < 50; ++n) {
    std::vector<Vec3> path;
    const double scale = std::pow(10.0, random.uniform(-3, 4));
    for (int i = 0; i < 40; ++i) {
      path.push_back(Vec3{random.uniform(-1, 1), random.uniform(-1, 1), random.uniform(-1, 1)} *
                     scale);
    }
    for (CameraMode mode : {CameraMode::track, CameraMode::fixed}) {
      CameraSettings settings;
      settings.mode = mode;
      settings.object_radius = random.uniform(0.01, 3) * scale;
      settings.width = n % 2 ? 640 : 300;  // wide and tall images
      settings.height = n % 2 ? 480 : 900;
      expect_object_always_in_view(path, settings);
    }
  }
}

TEST(Camera, TallImagesAreLimitedByTheirWidth) {
  CameraSettings settings;
  settings.width = 200;
  settings.height = 800;
  const CameraRig rig = place_camera(bounds_of({{0, 0, 0}}), settings);
  EXPECT_LT(rig.horizontal_fov_degrees, settings.vertical_fov_degrees);
  EXPECT_DOUBLE_EQ(rig.aspect, 0.25);
}

TEST(Camera, OnePointPathGetsACameraAtADistance) {
  CameraSettings settings;
  const PathBounds bounds = bounds_of({{1, 2, 3}});
  EXPECT_EQ(bounds.radius, 0);
  const CameraRig rig = place_camera(bounds, settings);
  EXPECT_GT(length(rig.location - Vec3{1, 2, 3}), settings.object_radius);
  expect_object_always_in_view({{1, 2, 3}}, settings);
}

TEST(Camera, FixedLooksAtThePathCentreTrackAtTheObject) {
  const PathBounds bounds = bounds_of({{0, 0, 0}, {4, 2, 0}});
  CameraSettings settings;
  settings.mode = CameraMode::fixed;
  EXPECT_TRUE(test::near_vec(camera_look_at(settings, bounds, {4, 2, 0}), {2, 1, 0}, 0));
  settings.mode = CameraMode::track;
  EXPECT_TRUE(test::near_vec(camera_look_at(settings, bounds, {4, 2, 0}), {4, 2, 0}, 0));
}

TEST(Camera, SkyIsUpUnlessTheViewIsVertical) {
  EXPECT_TRUE(test::near_vec(camera_sky({0, 5, -5}, {0, 0, 0}), {0, 1, 0}, 0));
  EXPECT_TRUE(test::near_vec(camera_sky({0, 5, 0}, {0, 0, 0}), {0, 0, 1}, 0));
  EXPECT_TRUE(test::near_vec(camera_sky({1e-9, -5, 0}, {0, 0, 0}), {0, 0, 1}, 0));
  EXPECT_TRUE(test::near_vec(camera_sky({1, 1, 1}, {1, 1, 1}), {0, 0, 1}, 0));
}

TEST(Camera, BoundsUseTheFarthestSampledPoint) {
  const PathBounds b = bounds_of({{-1, 0, 0}, {1, 0, 0}, {0, 0.5, 0}});
  EXPECT_TRUE(test::near_vec(b.center, {0, 0.25, 0}, 0));
  EXPECT_DOUBLE_EQ(b.radius, std::sqrt(1 + 0.0625));
}

}  // namespace
}  // namespace keyframe
