// Sub-frame times of the motion blur (motion_blur.hpp), against the formula written
// out here from its definition: N midpoints of N equal parts of the shutter interval
// [t_i - S / (2 fps), t_i + S / (2 fps)].
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "keyframe/motion/motion_blur.hpp"

namespace keyframe {
namespace {

// Times here are at most a few seconds: 1e-12 s is a few hundred ulps of them.
constexpr double kTimeTolerance = 1e-12;  // s

// The shutter interval, cut into `n` equal parts: the midpoint of part k.
double midpoint_of_part(double frame_time, double fps, double shutter, int n, int k) {
  const double open = frame_time - shutter / (2 * fps);
  const double part = shutter / fps / n;
  return open + (k + 0.5) * part;
}

TEST(MotionBlur, SubframesAreTheMidpointsOfEqualPartsOfTheShutter) {
  for (const double fps : {24.0, 30.0, 59.94, 1000.0}) {
    const FrameTiming timing{0.25, fps, 100};
    for (const double shutter : {0.5, 1.0, 0.01, 1.0 / 3}) {
      for (const int n : {2, 3, 8, 64}) {
        const MotionBlur blur{n, shutter};
        for (const std::uint64_t i : {0u, 1u, 57u, 99u}) {
          for (int k = 0; k < n; ++k) {
            EXPECT_NEAR(subframe_time(timing, i, blur, k),
                        midpoint_of_part(timing.time(i), fps, shutter, n, k), kTimeTolerance)
                << "fps " << fps << " S " << shutter << " N " << n << " frame " << i << " k " << k;
          }
        }
      }
    }
  }
}

TEST(MotionBlur, SubframesAreSymmetricAboutTheFrameAndSpanTheShutter) {
  const FrameTiming timing{-1.5, 30, 10};
  for (const int n : {2, 5, 16}) {
    const MotionBlur blur{n, 0.5};
    const double t = timing.time(4);
    double sum = 0;
    for (int k = 0; k < n; ++k) {
      const double before = t - subframe_time(timing, 4, blur, k);
      const double after = subframe_time(timing, 4, blur, n - 1 - k) - t;
      // The same offset either side, to the last bit but the frame time's rounding.
      EXPECT_NEAR(before, after, 4 * std::numeric_limits<double>::epsilon() * std::fabs(t));
      sum += subframe_time(timing, 4, blur, k);
    }
    // The mean sub-frame is the frame: the blurred frame's mean pose is the unblurred one.
    EXPECT_NEAR(sum / n, t, kTimeTolerance);
    // Half a part inside the shutter's opening and closing.
    const double half_part = 0.5 / 30 / n / 2;
    EXPECT_NEAR(subframe_time(timing, 4, blur, 0), t - 0.5 / 60 + half_part, kTimeTolerance);
    EXPECT_NEAR(subframe_time(timing, 4, blur, n - 1), t + 0.5 / 60 - half_part, kTimeTolerance);
  }
}

TEST(MotionBlur, AFullShutterStillKeepsSubframesInOrderFrameAfterFrame) {
  const FrameTiming timing{0, 24, 20};
  const MotionBlur blur{7, 1.0};
  double last = -1;
  for (std::uint64_t i = 0; i < timing.count; ++i) {
    for (int k = 0; k < blur.subframes; ++k) {
      const double t = subframe_time(timing, i, blur, k);
      EXPECT_GT(t, last) << "frame " << i << " sub-frame " << k;
      // Within the frame's own interval [t_i - 1/(2 fps), t_i + 1/(2 fps)].
      EXPECT_LT(std::fabs(t - timing.time(i)), 0.5 / timing.fps);
      last = t;
    }
  }
}

TEST(MotionBlur, OneSubframeIsNoBlur) {
  EXPECT_FALSE(MotionBlur{}.enabled());
  EXPECT_TRUE((MotionBlur{2, 0.5}.enabled()));
  // Were it asked for, the one sub-frame of N = 1 would be the frame itself.
  const FrameTiming timing{0, 30, 5};
  EXPECT_EQ(subframe_time(timing, 3, MotionBlur{1, 0.5}, 0), timing.time(3));
}

}  // namespace
}  // namespace keyframe
