// Rotation stage: slerp, Shoemake's Bezier and squad over the key quaternions.
#include "keyframe/motion/rotation_curve.hpp"

#include <algorithm>
#include <cmath>
#include <utility>
#include <vector>

#include "keyframe/motion/slerp.hpp"

namespace keyframe {

namespace {

// Below this |v| (radians), sin|v|/|v| and theta/sin(theta) are 1 to within 2e-25:
// the series' first term, and no division by (nearly) zero.
constexpr double kSmallAngle = 1e-12;
// Where |p + q| falls below this, p is (nearly) -q and their sum has no direction.
constexpr double kOppositeSum = 1e-9;

// Each piece of a spin turns by less than this: below 180 degrees the shortest arc
// and the angle as written go the same way.
constexpr double kMaxPieceTurn = kPi;  // radians

// Reduces the angle as track_builder.cpp does, so that a split piece's end quaternion is
// computed the same way as a key's.
Quat spin_quat(Vec3 axis, double radians) {
  return quat_from_axis_angle(axis, std::fmod(radians, 4 * kPi));
}

}  // namespace

Quat conjugate(Quat q) { return {q.w, -q.x, -q.y, -q.z}; }

Quat quat_double(Quat p, Quat q) { return q * (2 * dot(p, q)) - p; }

Quat quat_bisect(Quat p, Quat q, Quat fallback) {
  const Quat sum = p + q;
  const double l = length(sum);
  return l < kOppositeSum ? fallback : sum * (1 / l);
}

Quat quat_log(Quat q) {
  const double s = std::sqrt(q.x * q.x + q.y * q.y + q.z * q.z);
  // theta from atan2: accurate near 0 and near pi, where acos(w) is not.
  const double scale = s < kSmallAngle ? 1.0 : std::atan2(s, q.w) / s;
  return {0, q.x * scale, q.y * scale, q.z * scale};
}

Quat quat_exp(Quat v) {
  const double angle = std::sqrt(v.x * v.x + v.y * v.y + v.z * v.z);
  const double scale = angle < kSmallAngle ? 1.0 : std::sin(angle) / angle;
  return {std::cos(angle), v.x * scale, v.y * scale, v.z * scale};
}

RotationCurve::RotationCurve(const Track& track, RotationMode mode, bool spins,
                             TangentMode tangents)
    : mode_(mode) {
  const std::size_t n = track.size();
  first_piece_.reserve(n);
  keys_.push_back(track.orientation(0));
  std::vector<double> durations;  // of each piece, s
  for (std::size_t i = 0; i + 1 < n; ++i) {
    first_piece_.push_back(keys_.size() - 1);
    std::size_t pieces = 1;
    const double turn = track.angle(i + 1) - track.angle(i);
    if (spins && same_axis(track.axis(i), track.axis(i + 1))) {
      // floor(|turn| / pi) + 1 pieces turn by less than pi each.
      pieces = static_cast<std::size_t>(std::floor(std::fabs(turn) / kMaxPieceTurn)) + 1;
    }
    for (std::size_t k = 1; k < pieces; ++k) {
      const double fraction = static_cast<double>(k) / static_cast<double>(pieces);
      keys_.push_back(spin_quat(track.axis(i), track.angle(i) + turn * fraction));
    }
    keys_.push_back(track.orientation(i + 1));
    durations.insert(durations.end(), pieces,
                     (track.time(i + 1) - track.time(i)) / static_cast<double>(pieces));
  }
  first_piece_.push_back(keys_.size() - 1);
  if (mode == RotationMode::slerp) {
    // Each sample of a piece is then one sincos (interpolate.hpp).
    arcs_.reserve(keys_.size());
    for (std::size_t i = 0; i + 1 < keys_.size(); ++i) {
      arcs_.emplace_back(keys_[i], nearer_sign(keys_[i], keys_[i + 1]));
    }
    return;
  }
  if (keys_.size() < 2) return;

  // One hemisphere, in order: the curves below are built on these signs, and slerp
  // inside them never flips, so they do not jump where a dot product changes sign.
  for (std::size_t i = 1; i < keys_.size(); ++i) {
    keys_[i] = nearer_sign(keys_[i - 1], keys_[i]);
  }
  const std::size_t m = keys_.size();
  const Quat before = quat_double(keys_[1], keys_[0]);
  const Quat after = quat_double(keys_[m - 2], keys_[m - 1]);
  auto previous = [&](std::size_t i) { return i == 0 ? before : keys_[i - 1]; };
  auto next = [&](std::size_t i) { return i + 1 == m ? after : keys_[i + 1]; };
  // The tangent scales after and before curve key i (1, 1 with TangentMode::keys and at
  // the ends, whose phantoms mirror the end piece in time too).
  auto scales = [&](std::size_t i) {
    if (tangents == TangentMode::keys || i == 0 || i + 1 == m) return std::pair{1.0, 1.0};
    const double d_in = durations[i - 1], d_out = durations[i];
    return std::pair{2 * d_out / (d_in + d_out), 2 * d_in / (d_in + d_out)};
  };
  if (mode == RotationMode::bezier) {
    a_.resize(m);
    b_.resize(m);
    for (std::size_t i = 0; i < m; ++i) {
      const Quat q = keys_[i];
      // For a reflection and a key 180 degrees apart, q itself is 90 degrees from both.
      const Quat a_star = quat_bisect(quat_double(previous(i), q), next(i), q);
      const Quat b_star = quat_double(a_star, q);
      const auto [out, in] = scales(i);
      a_[i] = slerp(q, a_star, out / 3.0);
      b_[i] = slerp(q, b_star, in / 3.0);
    }
  } else {
    s_out_.resize(m);
    s_in_.resize(m);
    for (std::size_t i = 0; i < m; ++i) {
      const Quat q = keys_[i], inverse = conjugate(q);
      const Quat ahead = quat_log(inverse * next(i)), behind = quat_log(inverse * previous(i));
      const auto [out, in] = scales(i);
      if (out == 1 && in == 1) {
        s_out_[i] = s_in_[i] = normalized(q * quat_exp((ahead + behind) * -0.25));
        continue;
      }
      const Quat tangent = (ahead - behind) * 0.5;
      s_out_[i] = normalized(q * quat_exp((tangent * out - ahead) * 0.5));
      s_in_[i] = normalized(q * quat_exp((tangent * in + behind) * -0.5));
    }
  }
}

Quat RotationCurve::piece(std::size_t p, double v) const {
  const Quat q0 = keys_[p], q1 = keys_[p + 1];
  switch (mode_) {
    case RotationMode::slerp:
      return arcs_[p].at(v);
    case RotationMode::bezier: {
      // De Casteljau on the sphere: three levels of slerp.
      const Quat p01 = slerp(q0, a_[p], v), p12 = slerp(a_[p], b_[p + 1], v),
                 p23 = slerp(b_[p + 1], q1, v);
      const Quat p012 = slerp(p01, p12, v), p123 = slerp(p12, p23, v);
      return slerp(p012, p123, v);
    }
    case RotationMode::squad:
      return slerp(slerp(q0, q1, v), slerp(s_out_[p], s_in_[p + 1], v), 2 * v * (1 - v));
  }
  return q0;
}

Quat RotationCurve::orientation(std::size_t segment, double u) const {
  if (keys_.size() == 1) return keys_[0];
  const std::size_t first = first_piece_[segment];
  const std::size_t pieces = first_piece_[segment + 1] - first;
  // The keys themselves, not a curve's rounding of them.
  if (u == 0) return keys_[first];
  if (u == 1) return keys_[first + pieces];
  if (pieces == 1) return piece(first, u);
  // Pieces split the segment's u evenly; u outside [0, 1] extends the end pieces.
  const double x = u * static_cast<double>(pieces);
  const double k = std::clamp(std::floor(x), 0.0, static_cast<double>(pieces - 1));
  return piece(first + static_cast<std::size_t>(k), x - k);
}

const std::vector<std::pair<std::string, RotationMode>>& rotation_mode_words() {
  static const std::vector<std::pair<std::string, RotationMode>> words{
      {"slerp", RotationMode::slerp},
      {"bezier", RotationMode::bezier},
      {"squad", RotationMode::squad}};
  return words;
}

}  // namespace keyframe
