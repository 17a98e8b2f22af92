// The one mapping from an error to the exit status (load/run_error.hpp), which both
// programs report through: each kind of error, its status and its message.
#include <gtest/gtest.h>

#include <sstream>
#include <stdexcept>
#include <string>

#include "keyframe/camera/camera.hpp"
#include "keyframe/load/animation_options.hpp"
#include "keyframe/load/run_error.hpp"

namespace keyframe {
namespace {

// The status `error` gives, and what it reports, as "STATUS: MESSAGE".
template <class Error>
std::string reported(const Error& error) {
  std::ostringstream messages;
  int status = -1;
  try {
    throw error;
  } catch (...) {
    status = report_error(messages);
  }
  return std::to_string(status) + ": " + messages.str();
}

TEST(ReportError, GivesEachKindOfErrorItsStatus) {
  EXPECT_EQ(reported(UsageError("--ease: unknown timing")),
            std::to_string(kExitUsageError) + ": keyframe: error: --ease: unknown timing\n");
  EXPECT_EQ(reported(RunError("template: cannot open 'a.inc'")),
            std::to_string(kExitInputError) + ": keyframe: error: template: cannot open 'a.inc'\n");
  // Any runtime_error is bad input or a file the run cannot read or write: a glTF or
  // camera error, a write that failed.
  EXPECT_EQ(reported(CameraError("the camera comes too close")),
            std::to_string(kExitInputError) + ": keyframe: error: the camera comes too close\n");
  EXPECT_EQ(reported(std::runtime_error("cannot write 'a.pov'")),
            std::to_string(kExitInputError) + ": keyframe: error: cannot write 'a.pov'\n");
  EXPECT_EQ(reported(std::logic_error("a non-finite number")),
            std::to_string(kExitInternalError) +
                ": keyframe: a non-finite number; this is a bug in keyframe, please report it\n");
}

TEST(ReportError, RethrowsWhatItDoesNotMap) {
  std::ostringstream messages;
  EXPECT_THROW(
      {
        try {
          throw 42;
        } catch (...) {
          report_error(messages);
        }
      },
      int);
  EXPECT_EQ(messages.str(), "");
}

}  // namespace
}  // namespace keyframe
