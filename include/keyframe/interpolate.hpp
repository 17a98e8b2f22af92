// Interpolation between the keys of a Track.
//
// A pose between key i and key i+1 is evaluated at the segment parameter
// u = (t - t_i) / (t_{i+1} - t_i), in [0, 1]. Every curve here passes through the
// keys: evaluate(i, 0) is key i's pose and evaluate(i, 1) is key i+1's.
#pragma once

#include <cstddef>

#include "keyframe/math.hpp"
#include "keyframe/track.hpp"

namespace keyframe {

struct Pose {
  Vec3 position;
  Quat orientation;  // unit
};

// Linear interpolation: exactly a at u = 0 and exactly b at u = 1 (the form
// a + (b - a) u can miss b by an ulp).
inline Vec3 lerp(Vec3 a, Vec3 b, double u) { return a * (1 - u) + b * u; }

// Spherical linear interpolation on the great arc from unit q1 (u = 0) to unit q2
// (u = 1), at constant angular speed. This is the plain formula: when q1.q2 < 0 it
// takes the long way round; slerp_shortest() is what animates a rotation.
Quat slerp(Quat q1, Quat q2, double u);

// slerp on the shortest arc between the rotations q1 and q2: q2 is negated when
// q1.q2 < 0 (q and -q are the same rotation). Turns by at most 180 degrees.
Quat slerp_shortest(Quat q1, Quat q2, double u);

enum class TranslationMode { linear };
enum class RotationMode { slerp };

struct InterpolationOptions {
  TranslationMode translation = TranslationMode::linear;
  RotationMode rotation = RotationMode::slerp;
};

class Interpolator {
 public:
  Interpolator(const Track& track, InterpolationOptions options)
      : track_(track), options_(options) {}

  const Track& track() const { return track_; }

  // Pose on segment `segment` (key segment to segment+1) at parameter u in [0, 1].
  // A one-key track has one degenerate segment 0 whose pose is the key's.
  Pose evaluate(std::size_t segment, double u) const;
  Vec3 position(std::size_t segment, double u) const;
  Quat orientation(std::size_t segment, double u) const;

 private:
  const Track& track_;
  InterpolationOptions options_;
};

}  // namespace keyframe
