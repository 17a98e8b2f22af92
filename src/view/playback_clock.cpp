// The viewer's clock. Every change of state first brings the time up to `now` (with
// the old rate, loop and range), then changes, then anchors again: the time shown is
// always anchor_time_ + (now - anchor_wall_) * rate_, so no error builds up from the
// display rate or from how often update() is called.
#include "keyframe/view/playback_clock.hpp"

#include <algorithm>
#include <cmath>

#include "keyframe/motion/sampler.hpp"

namespace keyframe::view {
namespace {

// An end before the start is a one-frame range, so that every clamp below has an
// interval to clamp to.
PlaybackRange normalized(const PlaybackRange& range) {
  PlaybackRange r = range;
  if (!(r.end >= r.start)) r.end = r.start;
  return r;
}

}  // namespace

PlaybackClock::PlaybackClock(const PlaybackRange& range)
    : range_(normalized(range)), time_(range_.start), anchor_time_(range_.start) {}

void PlaybackClock::anchor(double now) {
  anchor_time_ = time_;
  anchor_wall_ = now;
}

void PlaybackClock::update(double now) {
  if (!playing_) return;
  // A wall clock read before the anchor (another thread's older reading) does not
  // take the time back.
  const double t = anchor_time_ + std::max(0.0, now - anchor_wall_) * rate_;
  if (t <= range_.end) {
    time_ = t;
    return;
  }
  if (loop_) {
    // By the remainder from the same anchor, not by subtracting one period: a call that
    // comes late (the window was dragged, the machine slept) lands where real time says.
    const double span = range_.end - range_.start;
    time_ = span > 0 ? range_.start + std::fmod(t - range_.start, span) : range_.start;
    return;
  }
  time_ = range_.end;
  playing_ = false;
  anchor(now);
}

void PlaybackClock::play(double now) {
  update(now);
  if (playing_) return;
  if (!loop_ && time_ >= range_.end) time_ = range_.start;
  playing_ = true;
  anchor(now);
}

void PlaybackClock::pause(double now) {
  update(now);
  playing_ = false;
  anchor(now);
}

void PlaybackClock::toggle(double now) {
  if (playing_) {
    pause(now);
  } else {
    play(now);
  }
}

void PlaybackClock::step(int frames, double now) {
  pause(now);
  const auto last = static_cast<std::int64_t>(frame_count() - 1);
  const std::int64_t target =
      std::clamp(static_cast<std::int64_t>(frame()) + std::int64_t{frames}, std::int64_t{0}, last);
  // On the grid as the renderer puts frames (start + i / fps, from i), and never past
  // the end, which the last frame may come a little before. Frame 0 is the start
  // itself, also when there is no rate (fps 0: one frame, and 0 / 0 is no time).
  time_ = target == 0
              ? range_.start
              : std::min(range_.end, range_.start + static_cast<double>(target) / range_.fps);
  anchor(now);
}

void PlaybackClock::seek(double t, double now) {
  update(now);
  // A NaN from a scrub widget goes to the start rather than into every later time.
  time_ = std::isnan(t) ? range_.start : std::clamp(t, range_.start, range_.end);
  anchor(now);
}

void PlaybackClock::set_rate(double rate, double now) {
  update(now);
  if (!std::isnan(rate)) rate_ = std::clamp(rate, kSlowestRate, kFastestRate);
  anchor(now);
}

void PlaybackClock::set_loop(bool loop, double now) {
  update(now);
  loop_ = loop;
  anchor(now);
}

void PlaybackClock::set_range(const PlaybackRange& range, double now) {
  // Up to `now` in the old range: the reload happens at `now`, not at the last update.
  update(now);
  range_ = normalized(range);
  time_ = std::clamp(time_, range_.start, range_.end);
  anchor(now);
}

std::uint64_t PlaybackClock::frame() const {
  if (!(range_.fps > 0)) return 0;
  // The same slack as the frame count: a time computed as start + i / fps that rounds
  // to a hair below frame i is still frame i.
  const double f = std::floor((time_ - range_.start) * range_.fps + kFrameCountSlack);
  if (!(f > 0)) return 0;
  const std::uint64_t last = frame_count() - 1;
  return f >= static_cast<double>(last) ? last : static_cast<std::uint64_t>(f);
}

std::uint64_t PlaybackClock::frame_count() const {
  // As the renderer counts them (motion/sampler.hpp), so frame i here is frame i there.
  const double count = unlimited_frame_count(range_.start, range_.end, range_.fps);
  // No rate (fps 0 or NaN) is a still: one frame. A count beyond 2^63 is capped before
  // converting, which would otherwise be undefined.
  if (!(count >= 1)) return 1;
  constexpr double kMaxCount = 9223372036854775808.0;  // 2^63
  return count >= kMaxCount ? std::uint64_t{1} << 63 : static_cast<std::uint64_t>(count);
}

}  // namespace keyframe::view
