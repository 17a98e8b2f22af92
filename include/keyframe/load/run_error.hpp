// The errors of a run that are not tied to a line of a file, and the one mapping from
// an error to the exit status, which both programs (run/, view/) report through.
#pragma once

#include <iosfwd>
#include <stdexcept>

namespace keyframe {

// A failure reported as "keyframe: error: ..." (not tied to a line of a file): exit
// status 1.
struct RunError : std::runtime_error {
  using std::runtime_error::runtime_error;
};
// The same for a bad option value: exit status 2.
struct UsageError : RunError {
  using RunError::RunError;
};

// Reports the exception being handled (call it from a catch block) to `messages` and
// returns its exit status (load/animation_options.hpp's ExitStatus): a UsageError 2,
// any other runtime_error 1 (RunError, a file that cannot be read or written, a glTF
// or camera error), as "keyframe: error: WHAT"; a logic_error, a broken invariant, 3,
// as a bug to report. Any other exception is rethrown.
int report_error(std::ostream& messages);

}  // namespace keyframe
