// A one-line counter on a terminal for runs long enough to wonder about.
#pragma once

#include <chrono>
#include <cstdint>
#include <iosfwd>

namespace keyframe {

// Redrawn in place at most five times a second, first after a quarter of a second
// (so short runs never show it), and erased when destroyed (before the summary).
class Progress {
 public:
  Progress(bool enabled, std::uint64_t total, std::ostream& out);
  Progress(const Progress&) = delete;
  Progress& operator=(const Progress&) = delete;
  ~Progress();

  void frame_done(std::uint64_t done) {
    // The clock is read once every 1024 frames: a frame takes a few microseconds.
    if (enabled_ && (done & 1023) == 0) redraw(done);
  }

 private:
  using Clock = std::chrono::steady_clock;
  void redraw(std::uint64_t done);

  bool enabled_;
  std::uint64_t total_;
  std::ostream& out_;
  Clock::time_point next_;
  bool shown_ = false;
};

}  // namespace keyframe
