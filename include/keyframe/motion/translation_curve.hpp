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
//
// TangentMode::time keeps every segment a cubic Hermite through its two keys but
// gives it the tangents of a velocity continuous in time. With durations
// h_i = t_{i+1} - t_i, the velocity v_i (units/s) at key i is
// - catmull-rom: the Barry-Goldman pyramid's with the keys' times as knots,
//   v_i = (p_i - p_{i-1}) / h_{i-1} - (p_{i+1} - p_{i-1}) / (h_{i-1} + h_i)
//         + (p_{i+1} - p_i) / h_i
//   (the non-uniform Catmull-Rom spline in t itself);
// - centripetal, chordal: the sum of the two sides' tangents in u over the sum of the
//   two durations, v_i = (m_i^in + m_i^out) / (h_{i-1} + h_i): the direction of the
//   spline's tangent, at the mean speed in time of its knot parameter over the two
//   segments;
// and segment i has the tangents m = v_i h_i at its start and v_{i+1} h_i at its end.
// The ends keep their tangents (the phantoms are mirrored in time too, h_{-1} = h_0).
#pragma once

#include <cstddef>
#include <string>
#include <utility>
#include <vector>

#include "keyframe/base/math.hpp"
#include "keyframe/input/track.hpp"

namespace keyframe {

enum class TranslationMode { linear, catmull_rom, centripetal, chordal };

// Each mode by its word, as --translation and a scene file's `translation` write it.
const std::vector<std::pair<std::string, TranslationMode>>& translation_mode_words();

class TranslationCurve {
 public:
  // Keeps a reference to `track`, whose keys it passes through.
  TranslationCurve(const Track& track, TranslationMode mode,
                   TangentMode tangents = TangentMode::keys);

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
