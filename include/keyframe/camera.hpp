// Where the camera stands and what it looks at.
//
// The camera stands still for the whole animation, at one location chosen from the
// sampled path: the path's bounding sphere, grown by the object's radius, fits
// inside the view cone (the cone inscribed in the image's frustum) with a margin.
// `track` then looks at the object in every frame; `fixed` looks at the path's
// centre. Either way the object is wholly in view in every frame:
// - fixed: the grown sphere is inside the cone, and the object is inside it;
// - track: the object is at the image centre, at distance >= D - R_path from the
//   camera, where D = (R_path + r) / sin(a) and a is the cone's half angle, so it
//   subtends at most asin(r / (D - R_path)) <= a.
#pragma once

#include <cstdint>

#include "keyframe/math.hpp"

namespace keyframe {

enum class CameraMode { track, fixed };

struct CameraSettings {
  CameraMode mode = CameraMode::track;
  int width = 640;                     // pixels: only the aspect ratio matters here
  int height = 480;                    // pixels
  double object_radius = 1.0;          // bounding radius of the template's object
  double vertical_fov_degrees = 40.0;  // full angle
};

// The sampled path: bounding box, and the bounding sphere about the box centre.
struct PathBounds {
  Vec3 min, max;
  Vec3 center;
  double radius = 0;
};

// Accumulates PathBounds from sampled positions, in two passes (box, then radius).
class PathBoundsBuilder {
 public:
  void add_to_box(Vec3 p);
  void finish_box();
  void add_to_radius(Vec3 p);
  PathBounds bounds() const { return bounds_; }

 private:
  PathBounds bounds_;
  bool empty_ = true;
};

struct CameraRig {
  Vec3 location;
  double horizontal_fov_degrees = 0;  // POV-Ray's `angle`
  double aspect = 4.0 / 3.0;          // width / height, POV-Ray's `right`
};

// The view direction from the path centre towards the camera: in front (-z), a
// little to the right and above, so that motion in x, y and z all show.
Vec3 camera_offset_direction();

CameraRig place_camera(const PathBounds& path, const CameraSettings& settings);

// What the camera looks at in a frame whose object is at `object_position`.
Vec3 camera_look_at(const CameraSettings& settings, const PathBounds& path, Vec3 object_position);

// A sky vector usable with this view: +y, unless the view is (nearly) vertical,
// where POV-Ray could not build a camera frame from it; then +z.
Vec3 camera_sky(Vec3 location, Vec3 look_at);

}  // namespace keyframe
