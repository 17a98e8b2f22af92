// The path of the object's origin through the keys.
//
// Segment i runs from key i (u = 0) to key i+1 (u = 1) and passes through both
// exactly. Every mode is a cubic per segment (linear is a degenerate one):
// - linear: p_i (1 - u) + p_{i+1} u.
// - catmull-rom: the uniform Catmull-Rom spline (tension 1/2): tangents
//   (p_{i+1} - p_{i-1}) / 2.
// - centripetal, chordal: the Barry-Goldman Catmull-Rom with knot steps
//   |p_{j+1} - p_j|^alpha, alpha = 1/2 and 1, written as the equal cubic Hermite.
// The ends use reflected phantom keys p_-1 = 2 p_0 - p_1 and p_n = 2 p_{n-1} - p_{n-2},
// so two keys give a straight line at constant speed. docs/interpolation.md has the
// formulas and their guards.
#pragma once

#include <cstddef>
#include <vector>

#include "keyframe/math.hpp"
#include "keyframe/track.hpp"

namespace keyframe {

enum class TranslationMode { linear, catmull_rom, centripetal, chordal };

class TranslationCurve {
 public:
  // Keeps a reference to `track`, whose keys it passes through.
  TranslationCurve(const Track& track, TranslationMode mode);

  // Segments: one fewer than the keys; a single key has one segment that stays put.
  std::size_t segment_count() const { return segments_.size(); }
  // u may leave [0, 1] (an overshooting timing curve): the segment's cubic goes on.
  Vec3 position(std::size_t segment, double u) const;
  // dp/du.
  Vec3 derivative(std::size_t segment, double u) const;

 private:
  struct Cubic {
    Vec3 c0, c1, c2, c3;  // p(u) = c0 + c1 u + c2 u^2 + c3 u^3
  };
  const Track& track_;
  TranslationMode mode_;
  std::vector<Cubic> segments_;
};

}  // namespace keyframe
