// POV-Ray scene text for one frame.
#pragma once

#include <cstdint>
#include <string>

#include "keyframe/camera.hpp"
#include "keyframe/interpolate.hpp"
#include "keyframe/number_format.hpp"

namespace keyframe {

// What stays the same in every frame of an animation.
struct SceneSettings {
  std::string template_include;  // as written in #include "...", relative to the frame
  // --trail: the trail include (trail_writer.hpp), included just before the template
  // so the template can draw it; empty without --trail, and the frame is as before.
  std::string trail_include;
  double aspect = 4.0 / 3.0;  // width / height: POV-Ray's `right`
  double object_radius = 1;
  PathBounds path;
  Vec3 camera_min, camera_max;  // the box of the camera's locations over the clip
  std::uint64_t frame_count = 1;
};

struct FrameState {
  std::uint64_t index = 0;
  double time = 0;  // s
  Pose pose;
  CameraView camera;
};

// The whole scene file of one frame, replacing the contents of `out`.
void write_scene(std::string& out, const SceneSettings& settings, const FrameState& frame);

// POV-Ray `matrix` triples for a pose: images of x, y, z, then the translation.
struct PovMatrix {
  double v[12];
};
PovMatrix pov_matrix(const Pose& pose);

}  // namespace keyframe
