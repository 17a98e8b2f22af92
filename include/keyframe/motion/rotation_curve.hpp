// The object's orientation through the keys.
//
// Segment i runs from key i (u = 0) to key i+1 (u = 1) and passes through both.
// - slerp: the shortest arc between the two keys, at constant angular speed.
// - bezier: Shoemake's (1985) spherical Bezier curve: keys brought into one
//   hemisphere in order, control points a_i = slerp(q_i, a*_i, 1/3) and
//   b_i = slerp(q_i, b*_i, 1/3) with a*_i = Bisect(Double(q_{i-1}, q_i), q_{i+1}) and
//   b*_i = Double(a*_i, q_i); segment i is q_i, a_i, b_{i+1}, q_{i+1}, evaluated by De
//   Casteljau's construction with slerp at each of its three levels.
// - squad: Shoemake's squad, s_i = q_i exp(-(log(q_i^-1 q_{i+1}) + log(q_i^-1 q_{i-1})) / 4),
//   squad(u) = slerp(slerp(q_i, q_{i+1}, u), slerp(s_i, s_{i+1}, u), 2u(1-u)).
// Both use the phantom ends q_-1 = Double(q_1, q_0) and q_n = Double(q_{n-2}, q_{n-1}),
// and the plain great-arc slerp inside (the hemisphere is chosen once, on the keys).
//
// With spins, a segment between keys about the same axis is split into pieces of
// less than 180 degrees of the angle as written, so that it turns the way written
// (0 -> 720 is two whole turns) in every mode; the pieces are keys of the curve.
//
// TangentMode::time scales each curve key's tangent on either side by that side's
// share of the two neighbouring durations (d_in before the key, d_out after it; a
// spin's pieces share their segment's evenly), Kochanek-Bartels' time adjustment:
// s_out = 2 d_out / (d_in + d_out) after the key, s_in = 2 d_in / (d_in + d_out)
// before it, so that the angular velocity, tangent / duration, is the same on both
// sides. bezier: a_i = slerp(q_i, a*_i, s_out / 3), b_i = slerp(q_i, b*_i, s_in / 3).
// squad: with L+ = log(q_i^-1 q_{i+1}), L- = log(q_i^-1 q_{i-1}) and the tangent
// T = (L+ - L-) / 2 of the symmetric s_i, the point after the key is
// q_i exp((s_out T - L+) / 2) and the one before it q_i exp(-(s_in T + L-) / 2) (both
// s_i when s_out = s_in = 1). The end keys keep theirs; every point stays on the unit
// sphere, and every key is still passed at its time.
#pragma once

#include <cstddef>
#include <string>
#include <utility>
#include <vector>

#include "keyframe/base/math.hpp"
#include "keyframe/input/track.hpp"
#include "keyframe/motion/slerp.hpp"

namespace keyframe {

enum class RotationMode { slerp, bezier, squad };

// Each mode by its word, as --rotation and a scene file's `rotation` write it.
const std::vector<std::pair<std::string, RotationMode>>& rotation_mode_words();

class RotationCurve {
 public:
  RotationCurve(const Track& track, RotationMode mode, bool spins,
                TangentMode tangents = TangentMode::keys);

  // u may leave [0, 1] (an overshooting timing curve): the curve goes on.
  Quat orientation(std::size_t segment, double u) const;

  // The curve's own keys: the track's, plus the pieces spins added.
  std::size_t piece_key_count() const { return keys_.size(); }

 private:
  Quat piece(std::size_t p, double v) const;

  RotationMode mode_;
  std::vector<Quat> keys_;                // piece ends
  std::vector<SlerpArc> arcs_;            // slerp mode: each piece's arc, on the shorter side
  std::vector<std::size_t> first_piece_;  // track segment i -> its first piece
  std::vector<Quat> a_, b_;               // bezier control points, one each per key
  std::vector<Quat> s_out_, s_in_;        // squad's inner points: after and before each key
};

// Shoemake's helpers, on unit quaternions.
Quat quat_double(Quat p, Quat q);  // 2 (p.q) q - p: p reflected through q
// (p + q) / |p + q|, or `fallback` where p = -q (every point of the great circle
// 90 degrees from both bisects them).
Quat quat_bisect(Quat p, Quat q, Quat fallback);
Quat quat_log(Quat unit);  // [0, theta v] for [cos theta, sin theta v]
Quat quat_exp(Quat pure);  // [cos |v|, sin |v| v / |v|] for [0, v]
Quat conjugate(Quat q);

}  // namespace keyframe
