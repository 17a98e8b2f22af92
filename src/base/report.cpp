// Reporting: diagnostics to standard error.
#include "keyframe/base/report.hpp"

#include <ostream>

namespace keyframe {

bool report(const Diagnostics& diagnostics, ReportOptions options, std::ostream& messages) {
  bool failed = diagnostics.has_errors();
  for (const Diagnostic& d : diagnostics.items()) {
    if (d.severity == Severity::warning && options.werror) {
      Diagnostic as_error = d;
      as_error.severity = Severity::error;
      as_error.message += " [--werror]";
      messages << diagnostics.format(as_error) << '\n';
      failed = true;
    } else if (d.severity == Severity::error || !options.quiet) {
      messages << diagnostics.format(d) << '\n';
    }
  }
  return failed;
}

}  // namespace keyframe
