// A POV-Ray camera as the viewer draws it. POV-Ray's perspective camera with
// `location L, sky S, up y, right x * aspect, angle A, look_at T` looks along
// d = (T - L) / |T - L|, with right = cross(S, d) and up = cross(d, right) (its axes are
// left-handed, and so are these formulas' results); A spans the image's width. The
// viewer draws in those same world axes, relative to L, so that positions of 1e5 units
// keep their precision in floats.
#pragma once

#include <array>
#include <optional>

#include "keyframe/base/math.hpp"
#include "keyframe/camera/camera.hpp"

namespace keyframe::view {

struct Projection {
  Vec3 location;
  Vec3 right, up, forward;     // unit, as POV-Ray builds them
  double tan_half_width = 1;   // of the horizontal field of view
  double tan_half_height = 1;  // of the vertical one
};

// The camera of `view` for an image of `aspect` (width / height). POV-Ray's image has
// the planned aspect, `planned_aspect`; a window of another shape keeps the vertical
// field of view, so the object keeps its share of the height.
Projection projection(const CameraView& view, double planned_aspect, double aspect);

// Where world point p lands in a width x height image: x right and y down in pixels
// from the top left corner (a pixel's centre at +0.5). Nothing behind the camera.
struct ImagePoint {
  double x = 0, y = 0;
};
std::optional<ImagePoint> image_point(const Projection& camera, Vec3 p, int width, int height);

// The matrices of OpenGL's pipeline for points given relative to the camera's
// location: the rotation into eye space (rows right, up, -forward), and a projection
// with its far plane at infinity (depth 1 - near / distance), column-major.
std::array<float, 16> eye_rotation(const Projection& camera);
std::array<float, 16> infinite_perspective(const Projection& camera, double near);

}  // namespace keyframe::view
