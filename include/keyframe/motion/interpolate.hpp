// Interpolation between the keys of a Track.
//
// A pose between key i and key i+1 is evaluated at the segment parameter
// u = (t - t_i) / (t_{i+1} - t_i), in [0, 1], after the timing curve (easing.hpp).
// Every curve passes through the keys: u = 0 is key i's pose and u = 1 key i+1's.
#pragma once

#include <cstddef>
#include <optional>

#include "keyframe/base/math.hpp"
#include "keyframe/input/track.hpp"
#include "keyframe/motion/arc_length.hpp"
#include "keyframe/motion/easing.hpp"
#include "keyframe/motion/rotation_curve.hpp"
#include "keyframe/motion/slerp.hpp"
#include "keyframe/motion/translation_curve.hpp"

namespace keyframe {

struct Pose {
  Vec3 position;
  Quat orientation;  // unit
};

enum class EaseScope {
  segment,  // the timing curve maps u inside every key segment
  whole,    // it maps the time of the whole animation
};

enum class SpeedMode {
  keys,      // the object is at each key at the key's time
  constant,  // it moves along its path at constant speed from the first key to the last
};

struct InterpolationOptions {
  TranslationMode translation = TranslationMode::linear;
  RotationMode rotation = RotationMode::slerp;
  bool spins = false;
  Ease ease;  // linear
  EaseScope ease_scope = EaseScope::segment;
  SpeedMode speed = SpeedMode::keys;
  TangentMode tangents = TangentMode::keys;
};

// The curves of one track, built once: translation, rotation and, for constant
// speed, the arc length table.
class Interpolator {
 public:
  Interpolator(const Track& track, const InterpolationOptions& options);
  // The arc length table refers to translation_: an Interpolator stays where it is made.
  Interpolator(const Interpolator&) = delete;
  Interpolator& operator=(const Interpolator&) = delete;

  const Track& track() const { return track_; }
  const InterpolationOptions& options() const { return options_; }
  // Present with SpeedMode::constant.
  const ArcLength* arc_length() const { return arc_length_ ? &*arc_length_ : nullptr; }

  // On key segment `segment` at parameter u (0 at its first key, 1 at the next).
  Vec3 position(std::size_t segment, double u) const { return translation_.position(segment, u); }
  // dp/du on the segment.
  Vec3 velocity(std::size_t segment, double u) const { return translation_.derivative(segment, u); }
  Quat orientation(std::size_t segment, double u) const {
    return rotation_.orientation(segment, u);
  }

 private:
  const Track& track_;
  InterpolationOptions options_;
  TranslationCurve translation_;
  RotationCurve rotation_;
  std::optional<ArcLength> arc_length_;
};

}  // namespace keyframe
