// POV-Ray scene text for one frame.
#pragma once

#include <cstdint>
#include <string>

#include "keyframe/camera.hpp"
#include "keyframe/interpolate.hpp"
#include "keyframe/motion_blur.hpp"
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
  // --motion-blur and --shutter (motion_blur.hpp). With sub-frames, each frame's own
  // scene says so in a comment (so that it changes, and its image is rendered again,
  // whenever the blur does); without, frames are as they always were.
  MotionBlur blur;
};

struct FrameState {
  std::uint64_t index = 0;
  double time = 0;  // s: the frame's time, or its sub-frame's
  Pose pose;
  CameraView camera;
  int subframe = -1;  // which sub-frame of frame `index` this is; -1: the frame itself
};

// The whole scene file of one frame, or of one of its sub-frames (which also declares
// KF_Subframe and KF_Subframes), replacing the contents of `out`.
void write_scene(std::string& out, const SceneSettings& settings, const FrameState& frame);

// POV-Ray `matrix` triples for a pose: images of x, y, z, then the translation.
struct PovMatrix {
  double v[12];
};
PovMatrix pov_matrix(const Pose& pose);

}  // namespace keyframe
