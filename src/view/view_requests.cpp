// The animation camera's view and the orbit view, as draw requests.
#include "view_requests.hpp"

#include <algorithm>
#include <cmath>
#include <deque>
#include <limits>

namespace keyframe::view {

namespace {

DrawRequest common(ViewedAnimation& animation, double t) {
  DrawRequest request;
  const SceneSettings& scene = animation.plan().scene;
  request.poses = animation.poses(t);
  request.animation_camera = animation.camera(t);
  request.ground = animation.ground();
  request.scenery = animation.plan().scenery;
  request.object_radius = scene.object_radius;
  request.planned_aspect = scene.aspect;
  request.time = t;
  return request;
}

}  // namespace

DrawRequest animation_request(ViewedAnimation& animation, double t, double aspect, bool trail) {
  DrawRequest request = common(animation, t);
  request.eye = projection(request.animation_camera, request.planned_aspect, aspect);
  // The planner keeps the camera out of every object's sphere: the near plane halfway
  // to the nearest sphere holds every object, and keeps depth precise at any scale.
  const std::deque<PlannedObject>& objects = animation.plan().objects;
  double farthest = 0, clear = std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i < objects.size(); ++i) {
    const double distance = length(request.poses[i].position - request.eye.location);
    farthest = std::max(farthest, distance);
    clear = std::min(clear, distance - objects[i].radius);
  }
  request.near = std::max(1e-6 * farthest, 0.5 * clear);
  request.trail = trail;
  return request;
}

DrawRequest orbit_request(ViewedAnimation& animation, double t, double aspect,
                          const OrbitCamera& orbit) {
  DrawRequest request = common(animation, t);
  const SceneSettings& scene = animation.plan().scene;
  // Far enough that the paths, the objects and the camera's own path all fit in a
  // 40-degree cone.
  double reach = scene.path.radius + scene.object_radius;
  for (Vec3 c : animation.camera_path()) reach = std::max(reach, length(c - scene.path.center));
  const double half_angle = degrees_to_radians(20);
  const double distance = orbit.zoom * 1.15 * reach / std::sin(half_angle);
  const Vec3 direction{std::cos(orbit.pitch) * std::sin(orbit.yaw), std::sin(orbit.pitch),
                       -std::cos(orbit.pitch) * std::cos(orbit.yaw)};
  CameraView view;
  view.look_at = scene.path.center;
  view.location = scene.path.center + direction * distance;
  view.sky = {0, 1, 0};
  view.angle_degrees = 2 * std::atan(std::tan(half_angle) * aspect) * 180 / kPi;
  request.eye = projection(view, aspect, aspect);
  request.near = 1e-4 * distance;
  request.trail = true;
  request.orbit_extras = true;
  return request;
}

}  // namespace keyframe::view
