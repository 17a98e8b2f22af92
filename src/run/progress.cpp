// Progress line on a terminal.
#include "keyframe/run/progress.hpp"

#include <ostream>

namespace keyframe {

namespace {
constexpr std::chrono::milliseconds kFirst{250}, kEvery{200};
}  // namespace

Progress::Progress(bool enabled, std::uint64_t total, std::ostream& out)
    : enabled_(enabled), total_(total), out_(out), next_(Clock::now() + kFirst) {}

void Progress::redraw(std::uint64_t done) {
  const Clock::time_point now = Clock::now();
  if (now < next_) return;
  next_ = now + kEvery;
  out_ << "\rkeyframe: writing frame " << done << " of " << total_ << " (" << done * 100 / total_
       << "%)" << std::flush;
  shown_ = true;
}

Progress::~Progress() {
  if (shown_) out_ << "\r\033[K" << std::flush;
}

}  // namespace keyframe
