// The whole run, as the command line asks for it: load and plan
// (load/planned_animation.hpp), then write every output asked for.
#pragma once

#include <iosfwd>

#include "keyframe/load/animation_options.hpp"

namespace keyframe {

// Runs it; messages go to `messages` (standard error). Nothing is written unless the
// input, the options and the template are all good, and a run that fails part-way
// leaves nothing of its own behind. Returns an ExitStatus.
int run_animation(const AnimationOptions& options, std::ostream& messages);

}  // namespace keyframe
