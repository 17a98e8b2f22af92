// The POV-Ray camera's axes and lens, as OpenGL matrices.
#include "keyframe/view/view_projection.hpp"

#include <cmath>

namespace keyframe::view {

Projection projection(const CameraView& view, double planned_aspect, double aspect) {
  Projection p;
  p.location = view.location;
  p.forward = normalized(view.look_at - view.location);
  p.right = normalized(cross(view.sky, p.forward));
  p.up = cross(p.forward, p.right);
  const double planned_half_width = std::tan(degrees_to_radians(view.angle_degrees) / 2);
  p.tan_half_height = planned_half_width / planned_aspect;
  p.tan_half_width = p.tan_half_height * aspect;
  return p;
}

std::optional<ImagePoint> image_point(const Projection& camera, Vec3 p, int width, int height) {
  const Vec3 d = p - camera.location;
  const double depth = dot(d, camera.forward);
  if (depth <= 0) return std::nullopt;
  const double sx = dot(d, camera.right) / (depth * camera.tan_half_width);  // -1 .. 1
  const double sy = dot(d, camera.up) / (depth * camera.tan_half_height);    // -1 .. 1
  return ImagePoint{(sx + 1) / 2 * width, (1 - sy) / 2 * height};
}

std::array<float, 16> eye_rotation(const Projection& camera) {
  const Vec3 r = camera.right, u = camera.up, b = camera.forward * -1.0;
  // Column-major: element (row, column) at column * 4 + row.
  return {static_cast<float>(r.x),
          static_cast<float>(u.x),
          static_cast<float>(b.x),
          0,
          static_cast<float>(r.y),
          static_cast<float>(u.y),
          static_cast<float>(b.y),
          0,
          static_cast<float>(r.z),
          static_cast<float>(u.z),
          static_cast<float>(b.z),
          0,
          0,
          0,
          0,
          1};
}

std::array<float, 16> infinite_perspective(const Projection& camera, double near) {
  std::array<float, 16> m{};
  m[0] = static_cast<float>(1 / camera.tan_half_width);
  m[5] = static_cast<float>(1 / camera.tan_half_height);
  m[10] = -1;
  m[11] = -1;
  m[14] = static_cast<float>(-2 * near);
  return m;
}

}  // namespace keyframe::view
