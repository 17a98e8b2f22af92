// One moment of the animation as every writer receives it: every object's pose and the
// camera's view at a frame's time, or at one of its sub-frames'. The POV-Ray scenes,
// the CSV tables and the glTF channels are all written from these, so they agree.
#pragma once

#include <cstdint>
#include <vector>

#include "keyframe/camera/camera.hpp"
#include "keyframe/motion/interpolate.hpp"

namespace keyframe {

struct FrameState {
  std::uint64_t index = 0;
  double time = 0;          // s: the frame's time, or its sub-frame's
  std::vector<Pose> poses;  // every object's, in the plan's order (one for a key file alone)
  CameraView camera;
  int subframe = -1;  // which sub-frame of frame `index` this is; -1: the frame itself
};

}  // namespace keyframe
