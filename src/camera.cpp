// Camera stage: one location for the whole animation, a look-at per frame.
#include "keyframe/camera.hpp"

#include <algorithm>
#include <cmath>

namespace keyframe {

namespace {

// Room around the grown bounding sphere, so the object never touches the frame edge
// (and antialiasing at the edge never clips it).
constexpr double kFramingMargin = 1.15;
// Below this sine of the angle between view direction and sky, POV-Ray's camera
// frame (built from their cross product) is ill-defined.
constexpr double kParallelSkySine = 1e-6;

Vec3 unit(Vec3 v) { return v * (1.0 / length(v)); }

}  // namespace

void PathBoundsBuilder::add_to_box(Vec3 p) {
  if (empty_) {
    bounds_.min = bounds_.max = p;
    empty_ = false;
    return;
  }
  bounds_.min = component_min(bounds_.min, p);
  bounds_.max = component_max(bounds_.max, p);
}

void PathBoundsBuilder::finish_box() {
  bounds_.center = (bounds_.min + bounds_.max) * 0.5;
  bounds_.radius = 0;
}

void PathBoundsBuilder::add_to_radius(Vec3 p) {
  bounds_.radius = std::max(bounds_.radius, length(p - bounds_.center));
}

Vec3 camera_offset_direction() { return unit({0.45, 0.3, -1.0}); }

CameraRig place_camera(const PathBounds& path, const CameraSettings& settings) {
  CameraRig rig;
  rig.aspect = static_cast<double>(settings.width) / settings.height;
  const double half_vertical = degrees_to_radians(settings.vertical_fov_degrees) / 2;
  const double half_horizontal = std::atan(std::tan(half_vertical) * rig.aspect);
  rig.horizontal_fov_degrees = 2 * half_horizontal * (180.0 / kPi);
  // The cone inscribed in the image frustum has the smaller half angle: a tall image
  // is limited by its width.
  const double half_cone = std::min(half_vertical, half_horizontal);
  // object_radius > 0 (checked with the options), so a one-point path still gets a
  // camera at a positive distance.
  const double reach = path.radius + settings.object_radius;
  const double distance = kFramingMargin * reach / std::sin(half_cone);
  rig.location = path.center + camera_offset_direction() * distance;
  return rig;
}

Vec3 camera_look_at(const CameraSettings& settings, const PathBounds& path, Vec3 object_position) {
  return settings.mode == CameraMode::track ? object_position : path.center;
}

Vec3 camera_sky(Vec3 location, Vec3 look_at) {
  const Vec3 up{0, 1, 0};
  const Vec3 view = look_at - location;
  const double view_length = length(view);
  if (view_length == 0 || length(cross(view, up)) < kParallelSkySine * view_length) {
    return {0, 0, 1};
  }
  return up;
}

}  // namespace keyframe
