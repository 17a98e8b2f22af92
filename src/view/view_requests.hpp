// What to draw at a time: the animation camera's view (the POV-Ray frame's), or the
// free orbit view of the whole path.
#pragma once

#include "gl_renderer.hpp"
#include "keyframe/view/viewed_animation.hpp"

namespace keyframe::view {

// Orbiting the path's centre: dragged round and zoomed by the wheel.
struct OrbitCamera {
  double yaw = -0.5;    // radians about +y, 0 looking along +z
  double pitch = 0.45;  // radians above the horizon
  double zoom = 1;      // distance over the one that shows the whole path
};

// The frame's own view at t, in an image of `aspect` (the window's; the planned one in
// a screenshot).
DrawRequest animation_request(ViewedAnimation& animation, double t, double aspect, bool trail);

// The orbit view: the whole path, every key, the camera's path and its frustum at t.
DrawRequest orbit_request(ViewedAnimation& animation, double t, double aspect,
                          const OrbitCamera& orbit);

}  // namespace keyframe::view
