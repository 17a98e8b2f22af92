// Motion blur: the sub-frames whose mean is a blurred frame's image.
//
// The shutter is open for S frame intervals (--shutter, 0 < S <= 1; 0.5 is a
// 180-degree shutter), centred on the frame's time t_i = t_first + i / fps, so that a
// blurred frame's mean pose is the unblurred one. The interval is cut into N equal
// parts (--motion-blur N) and sub-frame k (0 .. N-1) is at the midpoint of part k:
//
//     t_ik = t_i + S ((k + 1/2) / N - 1/2) / fps = t_i + S (2k + 1 - N) / (2 N fps)
//
// The midpoint rule is exact for the mean of anything linear in t, and its sub-frames
// are symmetric about t_i (k and N-1-k are the same offset either side, computed from
// the same integer). With S <= 1 the shutters of two frames never overlap, so
// sub-frames ascend frame after frame. Object and camera are both taken at t_ik: a
// camera that follows the object keeps it sharp and blurs the world, as a real one
// would. Before the first key and after the last the pose is held (sampler.hpp): the
// first and last frames are blurred only by the motion inside the clip.
#pragma once

#include <cstdint>

#include "keyframe/motion/sampler.hpp"

namespace keyframe {

constexpr int kMaxSubframes = 64;  // --motion-blur's limit: 64 renders a frame

struct MotionBlur {
  int subframes = 1;     // N; 1 is no blur (no sub-frame scenes at all)
  double shutter = 0.5;  // S, in frame intervals

  bool enabled() const { return subframes > 1; }
};

// t_ik above, in seconds; `subframe` is k in [0, blur.subframes).
inline double subframe_time(const FrameTiming& timing, std::uint64_t frame, const MotionBlur& blur,
                            int subframe) {
  const double parts = 2.0 * blur.subframes;
  return timing.time(frame) +
         blur.shutter * (2 * subframe + 1 - blur.subframes) / (parts * timing.fps);
}

}  // namespace keyframe
