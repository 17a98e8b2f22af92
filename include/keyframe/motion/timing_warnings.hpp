// Warnings about how the keys fall on the frames: poses a viewer may never see.
#pragma once

#include "keyframe/base/diagnostics.hpp"
#include "keyframe/input/raw_keyframes.hpp"
#include "keyframe/input/track.hpp"

namespace keyframe {

// Keys closer together than one frame: between them there is no frame, so one of
// the two poses may never be shown.
void warn_about_close_keys(const RawKeyframes& raw, const Track& track, double fps,
                           Diagnostics& diagnostics);

// The last key between two frames: the animation ends on the frame before it, so the
// last pose is never shown as written (the count rounds down, sampler.hpp).
void warn_about_last_key(const RawKeyframes& raw, const Track& track, double fps,
                         Diagnostics& diagnostics);

}  // namespace keyframe
