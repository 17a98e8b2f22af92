// Sampling a track at a fixed frame rate.
//
// Frame i is at t_first + i / fps, computed from i (never by adding 1/fps frame
// after frame, which drifts). There are N = floor((t_last - t_first) * fps + 1e-9) + 1
// frames: the count is rounded down, so the last key may fall between two frames
// and the last frame may come before it.
#pragma once

#include <cstddef>
#include <cstdint>
#include <optional>

#include "keyframe/interpolate.hpp"

namespace keyframe {

// Slack on the frame count: a duration that is a whole number of frames up to
// rounding still gets its last frame (keys at 0.3 s and 0.7 s at 10 fps:
// (0.7 - 0.3) * 10 = 3.9999999999999996 is 4 steps, so 5 frames).
constexpr double kFrameCountSlack = 1e-9;  // frames

struct FrameTiming {
  double start = 0;  // s
  double fps = 30;   // frames per second
  std::uint64_t count = 1;

  double time(std::uint64_t frame) const { return start + static_cast<double>(frame) / fps; }
};

// The frames of [start, end] at `fps`; nothing when there would be more than
// `max_frames` (or the count is not representable).
std::optional<FrameTiming> frame_timing(double start, double end, double fps,
                                        std::uint64_t max_frames);

// Frame count before any limit, as a double (for messages about the limit).
double unlimited_frame_count(double start, double end, double fps);

// Evaluates poses at increasing times with O(1) amortised segment search: the
// segment found last is where the next search starts. Earlier times work too
// (a binary search), they are just not the fast path.
//
// For a time t (seconds):
// 1. t is held to [t_first, t_last]: before the first key the first pose, after the
//    last key the last pose.
// 2. With EaseScope::whole, t is remapped through the timing curve over the whole
//    animation: t_first + T ease((t - t_first) / T).
// 3. The key segment i holding t gives u = (t - t_i) / (t_{i+1} - t_i); with
//    EaseScope::segment, u becomes ease(u).
// 4. Orientation is the rotation curve at (i, u). Position is the translation curve at
//    (i, u), or with SpeedMode::constant the point at distance L (t - t_first) / T
//    along it (t from step 2, so a whole-animation ease is the distance-time curve).
// An overshooting timing curve takes steps 3 and 4 past the ends of a segment, where
// the curves go on; past the first or last key, by at most one segment's parameter
// (u stays in [-1, 2]).
class Sampler {
 public:
  explicit Sampler(const Interpolator& interpolator) : interpolator_(interpolator) {}

  Pose pose(double t);
  Vec3 position(double t);

 private:
  struct Place {
    std::size_t segment;
    double u;  // after the timing curve
    double t;  // after the whole-animation timing curve, s
  };
  Place locate(double t);
  Vec3 position_at(const Place& place);

  const Interpolator& interpolator_;
  std::size_t segment_ = 0;
  std::size_t arc_cursor_ = 0;
};

}  // namespace keyframe
