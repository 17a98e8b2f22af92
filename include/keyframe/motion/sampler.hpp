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
#include <vector>

#include "keyframe/motion/interpolate.hpp"

namespace keyframe {

// Slack on the frame count: a duration that is a whole number of frames up to
// rounding still gets its last frame (keys at 0.3 s and 0.7 s at 10 fps:
// (0.7 - 0.3) * 10 = 3.9999999999999996 is 4 steps, so 5 frames).
constexpr double kFrameCountSlack = 1e-9;  // frames

// Step in u (unitless) of the central difference that gives the rotation curves' rate:
// its error, about step^2 |q'''| / 6 from the curve and 1e-16 / step from rounding, is
// near 1e-11 of the rate for any segment of up to half a turn.
constexpr double kRotationRateStep = 1e-5;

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
// How fast the object moves at one time, from the curves' derivatives there (not from
// the difference of two frames): speed = |dp/dt| in units/s, angular speed = |omega|
// in degrees/s.
struct MotionRates {
  double speed = 0;
  double angular_speed = 0;
};

class Sampler {
 public:
  explicit Sampler(const Interpolator& interpolator) : interpolator_(interpolator) {}

  Pose pose(double t);
  Vec3 position(double t);

  // The rates at t, by the chain rule through the steps above: dp/du (the translation
  // curve's own derivative) or, at constant speed, L / T, times du/dt (the timing
  // curve's slope); the rotation curve's rate in u by a central difference of step
  // kRotationRateStep, times du/dt. At a key, the rates of the segment that starts
  // there (at the last key, the one that ends there), as for the pose; before the
  // first key and after the last, where the pose is held, 0.
  MotionRates rates(double t);

 private:
  struct Place {
    std::size_t segment;
    double u;  // after the timing curve
    double t;  // after the whole-animation timing curve, s
  };
  // du/dt and dt'/dt (t' the time after the whole-animation curve), in 1/s and s/s.
  struct Rates {
    double du_dt = 0;
    double dwhole_dt = 0;
  };
  Place locate(double t, Rates* rates = nullptr);
  Vec3 position_at(const Place& place);

  const Interpolator& interpolator_;
  std::size_t segment_ = 0;
  std::size_t arc_cursor_ = 0;
};

// The times at which the sampler puts the object at each key's place, increasing: the
// keys' own times, except where the clock the curves see is not t: with
// EaseScope::whole (t' = t_first + T ease(x)) a key is passed where ease(x) reaches its
// share of the time, and with SpeedMode::constant where the distance travelled reaches
// its distance along the path. An overshooting ease passes a key more than once, and
// each time is listed (roots of ease(x) = y found by a scan of kPassingScan steps and
// bisection).
std::vector<double> key_passing_times(const Interpolator& interpolator);
constexpr int kPassingScan = 512;

}  // namespace keyframe
