// The viewer's time: real time from the wall clock, paused, stepped, scrubbed, looped,
// faster or slower. The shown time is always worked out from an anchor (a time and
// the wall clock when it was set) and never summed frame by frame, so a 2.5 s
// animation takes 2.5 s at any display rate and a long session does not drift.
#pragma once

#include <cstdint>

namespace keyframe::view {

// What the clock plays over: the animation's first and last frame times and its rate.
struct PlaybackRange {
  double start = 0;  // s: frame 0's time
  double end = 0;    // s: the last frame's time (start when there is one frame)
  double fps = 30;   // frame i is at start + i / fps
};

class PlaybackClock {
 public:
  static constexpr double kSlowestRate = 1.0 / 8;
  static constexpr double kFastestRate = 8;

  // Paused at the range's start, at rate 1, looping.
  explicit PlaybackClock(const PlaybackRange& range);

  // Every call takes `now`, the wall clock in seconds (steady, any origin).

  // Moves the time on to `now` when playing. Looping, past the end it wraps to the
  // start (by the remainder: a late call lands where real time says); not looping,
  // it stops at the end and pauses.
  void update(double now);

  double time() const { return time_; }
  bool playing() const { return playing_; }
  double rate() const { return rate_; }
  bool loop() const { return loop_; }
  const PlaybackRange& range() const { return range_; }

  // Playing from the end without loop starts again at the start.
  void play(double now);
  void pause(double now);
  void toggle(double now);

  // Pauses and moves `frames` frames (negative: back) on the frame grid, from the
  // frame at or before the current time: Right from a time between two frames lands
  // on the next frame, Left on the one before. Clamped to the first and last frame.
  void step(int frames, double now);

  // Scrubbing and key jumps: the time, clamped to the range; playing stays as it was.
  void seek(double t, double now);

  // Clamped to [kSlowestRate, kFastestRate]; faster() doubles, slower() halves.
  void set_rate(double rate, double now);
  void faster(double now) { set_rate(rate_ * 2, now); }
  void slower(double now) { set_rate(rate_ / 2, now); }

  void set_loop(bool loop, double now);

  // A reload: the new range, the time kept but clamped into it, playing, rate and loop
  // as they were.
  void set_range(const PlaybackRange& range, double now);

  // The frame at or before the current time (floor of (time - start) * fps, within a
  // rounding error of a frame time), clamped to the last frame.
  std::uint64_t frame() const;
  // How many frames the range holds.
  std::uint64_t frame_count() const;

 private:
  void anchor(double now);

  PlaybackRange range_;
  double time_ = 0;
  double anchor_time_ = 0;  // the time at anchor_wall_
  double anchor_wall_ = 0;  // the wall clock when it was anchored
  double rate_ = 1;
  bool playing_ = false;
  bool loop_ = true;
};

}  // namespace keyframe::view
