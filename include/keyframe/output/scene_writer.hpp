// POV-Ray scene text for one frame.
#pragma once

#include <cstdint>
#include <deque>
#include <string>

#include "keyframe/base/number_format.hpp"
#include "keyframe/camera/camera.hpp"
#include "keyframe/camera/frame_state.hpp"
#include "keyframe/load/planned_animation.hpp"
#include "keyframe/motion/interpolate.hpp"
#include "keyframe/motion/motion_blur.hpp"

namespace keyframe {

// The whole scene file of one frame, or of one of its sub-frames (which also declares
// KF_Subframe, KF_Subframes and KF_Subframe_Offset, and writes its camera out with that
// offset in its direction rather than as a look_at camera), replacing the contents of
// `out`. A scene file's frame (settings.named_objects) declares every object's pose as
// KF_<NAME>_Position, _Orientation, _Transform and its KF_<NAME>_Radius, and places each
// object (its `pov` include's KF_Object, or the template's); a key file's declares
// KF_Position, KF_Orientation and KF_Transform and places the template's KF_Object.
void write_scene(std::string& out, const SceneSettings& settings,
                 const std::deque<PlannedObject>& objects, const FrameState& frame);

// POV-Ray `matrix` triples for a pose: images of x, y, z, then the translation.
struct PovMatrix {
  double v[12];
};
PovMatrix pov_matrix(const Pose& pose);

}  // namespace keyframe
