// The command line both programs read: keyframe, and keyframe-view, which keyframe
// starts for a run with no outputs. One parse, one set of messages.
#pragma once

#include <optional>

#include "keyframe/load/animation_options.hpp"

namespace keyframe::cli {

// Parses argv into `options` and checks the option rules. Returns the exit status when
// the run ends here (--help, --version, a usage error, already reported on standard
// error or out), nothing when it goes on.
std::optional<int> parse_command_line(int argc, char** argv, AnimationOptions& options);

}  // namespace keyframe::cli
