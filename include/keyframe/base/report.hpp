// Printing an input's diagnostics, as --quiet and --werror ask.
#pragma once

#include <iosfwd>

#include "keyframe/base/diagnostics.hpp"

namespace keyframe {

struct ReportOptions {
  bool quiet = false;   // leave warnings out
  bool werror = false;  // print warnings as errors, and fail
};

// Prints every diagnostic to `messages`. True when there is an error (after --werror).
bool report(const Diagnostics& diagnostics, ReportOptions options, std::ostream& messages);

}  // namespace keyframe
