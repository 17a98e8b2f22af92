// The one mapping from an error to the exit status.
#include "keyframe/load/run_error.hpp"

#include <ostream>

#include "keyframe/load/animation_options.hpp"

namespace keyframe {

int report_error(std::ostream& messages) {
  try {
    throw;
  } catch (const UsageError& e) {
    messages << "keyframe: error: " << e.what() << '\n';
    return kExitUsageError;
  } catch (const std::runtime_error& e) {
    messages << "keyframe: error: " << e.what() << '\n';
    return kExitInputError;
  } catch (const std::logic_error& e) {
    // A broken invariant (a non-finite number reaching a scene, say): say so plainly
    // rather than abort. What was already put in place is whole.
    messages << "keyframe: " << e.what() << "; this is a bug in keyframe, please report it\n";
    return kExitInternalError;
  }
}

}  // namespace keyframe
