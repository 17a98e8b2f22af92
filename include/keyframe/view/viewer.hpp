// The live viewer (docs/viewer.md): `keyframe INFILE` with no outputs. It shows the
// animation as the POV-Ray frames will show it (the same poses, the same planned
// camera), plays it in real time, and reloads it whenever one of its files is saved;
// with --screenshot it draws one view off-screen and exits.
#pragma once

#include <iosfwd>

#include "keyframe/load/animation_options.hpp"

namespace keyframe::view {

// Loads the animation (input errors are reported to `messages` before any window
// opens) and shows it until the window is closed. Returns the exit status: 0, 1 for
// bad input or no display (`cannot open a window (REASON)`), 2 for a bad --at.
int run_viewer(const AnimationOptions& options, std::ostream& messages);

}  // namespace keyframe::view
