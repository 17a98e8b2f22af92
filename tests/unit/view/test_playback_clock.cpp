// The viewer's clock: real time from an anchor, pause, step, seek, loop, rate, reload.
// Wall clock values are given explicitly; an origin far from 0 (as a steady clock's
// is) checks that only differences of the wall clock matter.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <vector>

#include "keyframe/view/playback_clock.hpp"

namespace keyframe::view {
namespace {

// Frames 0..25 at 1.0, 1.1, ..., 3.5: 2.5 s at 10 fps, starting away from 0.
constexpr PlaybackRange kRange{1.0, 3.5, 10};
constexpr double kWall = 5000.25;         // s: the wall clock when each test begins
constexpr double kTimeTolerance = 1e-12;  // s

TEST(PlaybackClock, StartsPausedAtTheStartAtRateOneLooping) {
  const PlaybackClock clock(kRange);
  EXPECT_EQ(clock.time(), 1.0);
  EXPECT_FALSE(clock.playing());
  EXPECT_EQ(clock.rate(), 1.0);
  EXPECT_TRUE(clock.loop());
  EXPECT_EQ(clock.frame(), 0u);
  EXPECT_EQ(clock.frame_count(), 26u);
}

TEST(PlaybackClock, PausedTheTimeStaysPlayingItFollowsTheWallClock) {
  PlaybackClock clock(kRange);
  clock.update(kWall + 1);
  EXPECT_EQ(clock.time(), 1.0);
  clock.play(kWall + 1);
  clock.update(kWall + 1.5);
  EXPECT_NEAR(clock.time(), 1.5, kTimeTolerance);
  // Paused at the wall clock of the pause, not at the last update.
  clock.pause(kWall + 1.75);
  EXPECT_FALSE(clock.playing());
  EXPECT_NEAR(clock.time(), 1.75, kTimeTolerance);
  clock.update(kWall + 9);
  EXPECT_NEAR(clock.time(), 1.75, kTimeTolerance);
  // The time paused is not played: it goes on from where it stopped.
  clock.toggle(kWall + 10);
  EXPECT_TRUE(clock.playing());
  clock.update(kWall + 10.5);
  EXPECT_NEAR(clock.time(), 2.25, kTimeTolerance);
  clock.toggle(kWall + 10.75);
  EXPECT_FALSE(clock.playing());
  EXPECT_NEAR(clock.time(), 2.5, kTimeTolerance);
  // play() while playing changes nothing.
  clock.play(kWall + 11);
  clock.play(kWall + 11.25);
  clock.update(kWall + 11.5);
  EXPECT_NEAR(clock.time(), 3.0, kTimeTolerance);
}

TEST(PlaybackClock, TheRangeTakesItsLengthOfWallClockHoweverOftenItIsUpdated) {
  for (const int calls : {1, 7, 10000}) {
    SCOPED_TRACE(calls);
    PlaybackClock clock(kRange);
    clock.set_loop(false, kWall);
    clock.play(kWall);
    for (int i = 1; i <= calls; ++i) clock.update(kWall + 2.4 * i / calls);
    EXPECT_NEAR(clock.time(), 3.4, kTimeTolerance);
    clock.update(kWall + 2.499);
    EXPECT_TRUE(clock.playing());
    EXPECT_NEAR(clock.time(), 3.499, kTimeTolerance);
    clock.update(kWall + 2.501);
    EXPECT_FALSE(clock.playing());
    EXPECT_EQ(clock.time(), 3.5);
  }
}

TEST(PlaybackClock, ManyUpdatesLandExactlyWhereOneDoes) {
  // Uneven display frames, at a rate with no exact binary fraction: a time summed
  // update by update rounds at every step; one worked out from the anchor is the same
  // number whichever updates came before.
  PlaybackClock once(kRange), often(kRange);
  for (PlaybackClock* clock : {&once, &often}) {
    clock->play(kWall);
    clock->set_rate(1.0 / 3, kWall);
  }
  const double end = kWall + 6.9;
  std::uint32_t state = 12345;
  double now = kWall;
  while (now < end) {
    state = state * 1664525u + 1013904223u;  // a fixed sequence of frame times
    now = std::fmin(end, now + 0.004 + 0.012 * (state >> 8) / double{1 << 24});
    often.update(now);
  }
  once.update(end);
  EXPECT_NEAR(once.time(), 1.0 + 6.9 / 3, kTimeTolerance);
  EXPECT_EQ(often.time(), once.time()) << "differ by " << often.time() - once.time() << " s";
}

TEST(PlaybackClock, LoopingWrapsByTheRemainderEvenWhenUpdatedLate) {
  PlaybackClock clock(kRange);
  clock.play(kWall);
  clock.update(kWall + 2.5);
  EXPECT_NEAR(clock.time(), 3.5, kTimeTolerance);
  clock.update(kWall + 3);
  EXPECT_NEAR(clock.time(), 1.5, kTimeTolerance);
  EXPECT_TRUE(clock.playing());
  // Seven periods later in one update (the window was dragged): where real time says.
  clock.update(kWall + 7 * 2.5 + 0.75);
  EXPECT_NEAR(clock.time(), 1.75, 1e-11);
  clock.update(kWall + 7 * 2.5 + 1.25);
  EXPECT_NEAR(clock.time(), 2.25, 1e-11);
  EXPECT_TRUE(clock.playing());
}

TEST(PlaybackClock, NotLoopingItStopsAtTheEndAndPlayStartsAgain) {
  PlaybackClock clock(kRange);
  clock.set_loop(false, kWall);
  EXPECT_FALSE(clock.loop());
  clock.play(kWall);
  clock.update(kWall + 1);
  EXPECT_NEAR(clock.time(), 2.0, kTimeTolerance);
  clock.update(kWall + 40);
  EXPECT_EQ(clock.time(), 3.5);
  EXPECT_FALSE(clock.playing());
  EXPECT_EQ(clock.frame(), 25u);
  clock.update(kWall + 41);
  EXPECT_EQ(clock.time(), 3.5);
  // From the end, play starts at the start, and plays from the wall clock of the play.
  clock.play(kWall + 50);
  EXPECT_TRUE(clock.playing());
  EXPECT_EQ(clock.time(), 1.0);
  clock.update(kWall + 50.5);
  EXPECT_NEAR(clock.time(), 1.5, kTimeTolerance);
  // Not from anywhere else: a pause and a play just continue.
  clock.pause(kWall + 51);
  clock.play(kWall + 52);
  clock.update(kWall + 52.5);
  EXPECT_NEAR(clock.time(), 2.5, kTimeTolerance);
  // Loop turned on again while playing: from the time it was then (3.0), and past the
  // end round to the start.
  clock.set_loop(true, kWall + 53);
  clock.update(kWall + 54.5);
  EXPECT_NEAR(clock.time(), 2.0, kTimeTolerance);
  EXPECT_TRUE(clock.playing());
}

TEST(PlaybackClock, StepsAlongTheFrameGridAndPauses) {
  PlaybackClock clock(kRange);
  clock.step(1, kWall);
  EXPECT_EQ(clock.time(), 1.0 + 1 / 10.0);
  EXPECT_EQ(clock.frame(), 1u);
  clock.step(3, kWall);
  EXPECT_EQ(clock.time(), 1.0 + 4 / 10.0);
  EXPECT_EQ(clock.frame(), 4u);
  clock.step(-2, kWall);
  EXPECT_EQ(clock.time(), 1.0 + 2 / 10.0);
  // Stepping while playing pauses at the frame, from the time at the step.
  clock.play(kWall);
  clock.step(1, kWall + 0.25);  // at 1.45, frame 4: frame 5
  EXPECT_FALSE(clock.playing());
  EXPECT_EQ(clock.time(), 1.0 + 5 / 10.0);
  clock.update(kWall + 3);
  EXPECT_EQ(clock.time(), 1.0 + 5 / 10.0);
}

TEST(PlaybackClock, StepsFromTheFrameAtOrBeforeATimeBetweenFrames) {
  PlaybackClock clock(kRange);
  clock.seek(1.45, kWall);  // between frames 4 and 5
  EXPECT_EQ(clock.frame(), 4u);
  clock.step(1, kWall);
  EXPECT_EQ(clock.frame(), 5u);
  EXPECT_EQ(clock.time(), 1.0 + 5 / 10.0);
  clock.seek(1.45, kWall);
  clock.step(-1, kWall);
  EXPECT_EQ(clock.frame(), 3u);
  EXPECT_EQ(clock.time(), 1.0 + 3 / 10.0);
  // A time a rounding error below frame 7 is frame 7: one step on is frame 8.
  clock.seek(std::nextafter(1.0 + 7 / 10.0, 0.0), kWall);
  EXPECT_EQ(clock.frame(), 7u);
  clock.step(1, kWall);
  EXPECT_EQ(clock.frame(), 8u);
  // Half a frame below is not.
  clock.seek(1.0 + 6.5 / 10.0, kWall);
  EXPECT_EQ(clock.frame(), 6u);
}

TEST(PlaybackClock, StepsStopAtTheFirstAndLastFrame) {
  PlaybackClock clock(kRange);
  clock.step(-1, kWall);
  EXPECT_EQ(clock.time(), 1.0);
  clock.step(24, kWall);
  EXPECT_EQ(clock.frame(), 24u);
  clock.step(5, kWall);
  EXPECT_EQ(clock.frame(), 25u);
  EXPECT_EQ(clock.time(), 3.5);
  clock.step(1, kWall);
  EXPECT_EQ(clock.time(), 3.5);
  clock.step(-1000, kWall);
  EXPECT_EQ(clock.time(), 1.0);
  // A last key between two frames: the last frame comes before it, and stepping
  // never goes past it (0.25 s at 10 fps: frames at 0, 0.1, 0.2).
  PlaybackClock uneven(PlaybackRange{0, 0.25, 10});
  EXPECT_EQ(uneven.frame_count(), 3u);
  uneven.step(10, kWall);
  EXPECT_EQ(uneven.frame(), 2u);
  EXPECT_EQ(uneven.time(), 0.2);
  uneven.seek(0.25, kWall);
  EXPECT_EQ(uneven.frame(), 2u);
}

TEST(PlaybackClock, RateHalvesDoublesAndStaysWithinItsBounds) {
  PlaybackClock clock(kRange);
  clock.play(kWall);
  clock.update(kWall + 0.5);
  EXPECT_NEAR(clock.time(), 1.5, kTimeTolerance);
  // A change of rate takes effect from its own wall clock, without a jump.
  clock.slower(kWall + 1);
  EXPECT_EQ(clock.rate(), 0.5);
  EXPECT_NEAR(clock.time(), 2.0, kTimeTolerance);
  clock.update(kWall + 2);
  EXPECT_NEAR(clock.time(), 2.5, kTimeTolerance);
  clock.faster(kWall + 2);
  clock.faster(kWall + 2);
  EXPECT_EQ(clock.rate(), 2.0);
  clock.update(kWall + 2.25);
  EXPECT_NEAR(clock.time(), 3.0, kTimeTolerance);

  for (int i = 0; i < 10; ++i) clock.slower(kWall + 3);
  EXPECT_EQ(clock.rate(), PlaybackClock::kSlowestRate);
  EXPECT_EQ(clock.rate(), 1.0 / 8);
  for (int i = 0; i < 10; ++i) clock.faster(kWall + 3);
  EXPECT_EQ(clock.rate(), PlaybackClock::kFastestRate);
  EXPECT_EQ(clock.rate(), 8.0);
  clock.set_rate(0, kWall + 3);
  EXPECT_EQ(clock.rate(), 1.0 / 8);
  clock.set_rate(-4, kWall + 3);
  EXPECT_EQ(clock.rate(), 1.0 / 8);
  clock.set_rate(1000, kWall + 3);
  EXPECT_EQ(clock.rate(), 8.0);
  clock.set_rate(1.5, kWall + 3);
  EXPECT_EQ(clock.rate(), 1.5);
}

TEST(PlaybackClock, SeekIsClampedAndKeepsPlaying) {
  PlaybackClock clock(kRange);
  clock.seek(-3, kWall);
  EXPECT_EQ(clock.time(), 1.0);
  clock.seek(99, kWall);
  EXPECT_EQ(clock.time(), 3.5);
  clock.seek(2.0, kWall);
  EXPECT_EQ(clock.time(), 2.0);
  EXPECT_FALSE(clock.playing());
  clock.update(kWall + 1);
  EXPECT_EQ(clock.time(), 2.0);
  clock.play(kWall + 1);
  clock.seek(1.25, kWall + 2);
  EXPECT_TRUE(clock.playing());
  clock.update(kWall + 2.5);
  EXPECT_NEAR(clock.time(), 1.75, kTimeTolerance);
}

TEST(PlaybackClock, AReloadKeepsTheTimeClampedIntoTheNewRange) {
  PlaybackClock clock(kRange);
  clock.seek(3.0, kWall);
  clock.set_range(PlaybackRange{1.0, 2.0, 24}, kWall);
  EXPECT_EQ(clock.time(), 2.0);
  EXPECT_EQ(clock.range().end, 2.0);
  EXPECT_EQ(clock.range().fps, 24.0);
  EXPECT_EQ(clock.frame_count(), 25u);
  EXPECT_EQ(clock.frame(), 24u);
  clock.set_range(PlaybackRange{0.0, 10.0, 24}, kWall);
  EXPECT_EQ(clock.time(), 2.0);
  clock.set_range(PlaybackRange{2.5, 4.0, 24}, kWall);
  EXPECT_EQ(clock.time(), 2.5);
  EXPECT_FALSE(clock.playing());
}

TEST(PlaybackClock, AReloadWhilePlayingGoesOnFromTheTimeAtTheReload) {
  PlaybackClock clock(kRange);
  clock.set_rate(2, kWall);
  clock.set_loop(false, kWall);
  clock.play(kWall);
  clock.update(kWall + 0.5);
  EXPECT_NEAR(clock.time(), 2.0, kTimeTolerance);
  // Reloaded a quarter of a second after the last update: 2.5 then, kept.
  clock.set_range(PlaybackRange{0.0, 10.0, 30}, kWall + 0.75);
  EXPECT_NEAR(clock.time(), 2.5, kTimeTolerance);
  EXPECT_TRUE(clock.playing());
  EXPECT_EQ(clock.rate(), 2.0);
  EXPECT_FALSE(clock.loop());
  clock.update(kWall + 1.75);
  EXPECT_NEAR(clock.time(), 4.5, kTimeTolerance);
  // A reload to a range that ends before the time: at its end, and the next update
  // stops there (not looping).
  clock.set_range(PlaybackRange{0.0, 3.0, 30}, kWall + 1.75);
  EXPECT_EQ(clock.time(), 3.0);
  clock.update(kWall + 2);
  EXPECT_EQ(clock.time(), 3.0);
  EXPECT_FALSE(clock.playing());
}

TEST(PlaybackClock, CountsFramesAsTheRendererDoes) {
  EXPECT_EQ(PlaybackClock(PlaybackRange{0.3, 0.7, 10}).frame_count(),
            5u);  // 3.9999999999999996 steps
  EXPECT_EQ(PlaybackClock(PlaybackRange{0, 2.5, 30}).frame_count(), 76u);
  EXPECT_EQ(PlaybackClock(PlaybackRange{2, 2, 30}).frame_count(), 1u);
  // An end before the start is one frame at the start.
  PlaybackClock backwards(PlaybackRange{2, 1, 30});
  EXPECT_EQ(backwards.frame_count(), 1u);
  EXPECT_EQ(backwards.time(), 2.0);
  backwards.seek(1.5, kWall);
  EXPECT_EQ(backwards.time(), 2.0);
}

TEST(PlaybackClock, OneFrameStaysAtItsTime) {
  PlaybackClock still(PlaybackRange{2, 2, 30});
  still.play(kWall);
  still.update(kWall + 5);
  EXPECT_EQ(still.time(), 2.0);
  still.step(1, kWall + 5);
  EXPECT_EQ(still.time(), 2.0);
  EXPECT_EQ(still.frame(), 0u);
}

}  // namespace
}  // namespace keyframe::view
