// What a reload says, from the messages its load wrote (each error or warning one
// line, as the batch run prints them): a failed one on standard error and in the
// window's banner, a good one as one line on standard error.
// Public so that it is unit-tested.
#pragma once

#include <string>

namespace keyframe::view {

struct FailedReload {
  std::string error_line;  // the first message, for standard error
  std::string banner;      // the first few, for the window
};
FailedReload failed_reload(const std::string& messages);

// "keyframe: reloaded anim.key: 12 keys, 4 s", with the first warning after a "; "
// and how many more there are, if any.
std::string reloaded_line(const std::string& description, const std::string& messages);

}  // namespace keyframe::view
