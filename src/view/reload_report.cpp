// A reload's report (reload_report.hpp).
#include "keyframe/view/reload_report.hpp"

#include <sstream>
#include <vector>

namespace keyframe::view {

namespace {

// The banner holds this many messages: the first errors, not a screenful.
constexpr std::size_t kBannerLines = 6;

std::vector<std::string> lines_of(const std::string& text) {
  std::vector<std::string> lines;
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);) lines.push_back(line);
  return lines;
}

}  // namespace

FailedReload failed_reload(const std::string& messages) {
  std::vector<std::string> lines = lines_of(messages);
  if (lines.empty()) lines.push_back("keyframe: error: the animation did not load");
  FailedReload report;
  report.error_line = lines.front() + "\n";
  for (std::size_t i = 0; i < lines.size() && i < kBannerLines; ++i) {
    report.banner += lines[i] + "\n";
  }
  return report;
}

std::string reloaded_line(const std::string& description, const std::string& messages) {
  const std::vector<std::string> warnings = lines_of(messages);
  std::string line = "keyframe: reloaded " + description;
  if (!warnings.empty()) {
    line += "; " + warnings.front();
    if (warnings.size() > 1) line += " (and " + std::to_string(warnings.size() - 1) + " more)";
  }
  return line + "\n";
}

}  // namespace keyframe::view
