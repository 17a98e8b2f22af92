// The viewer's window: playback, the keys, the timeline and overlay, live reload and
// POV-Ray's picture of the moment (docs/viewer.md).
#pragma once

#include <iosfwd>
#include <memory>

#include "keyframe/load/animation_options.hpp"
#include "keyframe/view/viewed_animation.hpp"

namespace keyframe::view {

// Shows `animation` from time `start` (paused there when --at or --at-frame asked for
// it, else playing) until the window is closed or Q or Esc is pressed: exit status 0,
// or 1 when no window can be opened.
int run_window(const AnimationOptions& options, std::unique_ptr<ViewedAnimation> animation,
               double start, std::ostream& messages);

}  // namespace keyframe::view
