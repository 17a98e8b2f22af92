// Distance along the translation curve, for motion at constant speed.
#pragma once

#include <cstddef>
#include <vector>

#include "keyframe/motion/translation_curve.hpp"

namespace keyframe {

class ArcLength {
 public:
  explicit ArcLength(const TranslationCurve& curve);

  double total() const { return cumulative_.back(); }
  // Distance from the first key to key `key` along the curve.
  double key_distance(std::size_t key) const;

  struct Place {
    std::size_t segment;
    double u;
  };
  // The point at `distance` from the first key along the curve, for distance in
  // [0, total()]. `cursor` remembers where the last search ended, so increasing
  // distances cost O(1) amortised.
  Place locate(double distance, std::size_t& cursor) const;

  // Position at `distance`; beyond either end (an overshooting timing curve) the
  // motion goes on along the end's tangent.
  Vec3 position(double distance, std::size_t& cursor) const;

 private:
  // Arc length of segment `segment` from u0 to u1 (Gauss-Legendre, 5 points).
  double length_between(std::size_t segment, double u0, double u1) const;

  const TranslationCurve& curve_;
  // Cumulative length at the ends of kSubdivisions equal u-steps of every segment.
  std::vector<double> cumulative_;
};

}  // namespace keyframe
