// Translation stage: the cubic of every segment, from its four neighbouring keys.
#include "keyframe/motion/translation_curve.hpp"

#include <cmath>
#include <vector>

namespace keyframe {

namespace {

double knot_step(Vec3 a, Vec3 b, double alpha) {
  // alpha = 0 is the uniform spline: every step is 1, even between equal keys.
  return alpha == 0 ? 1.0 : std::pow(length(b - a), alpha);
}

// (b - a) / step, or nothing where the two keys coincide: the limit of the
// difference quotient as the keys meet is 0 for alpha < 1, and for alpha = 1 no
// direction is better than another.
Vec3 quotient(Vec3 a, Vec3 b, double step) { return step > 0 ? (b - a) * (1 / step) : Vec3{}; }

double alpha_of(TranslationMode mode) {
  switch (mode) {
    case TranslationMode::centripetal:
      return 0.5;
    case TranslationMode::chordal:
      return 1.0;
    default:
      return 0.0;
  }
}

// The tangent at p1 of the Catmull-Rom spline through p0, p1, p2 with knots t0 < t1 < t2
// (steps d01 = t1 - t0, d12 = t2 - t1), for the segment p1 -> p2 parameterised by
// u in [0, 1] (hence the factor d12):
//   m1 = d12 ((p1 - p0)/d01 - (p2 - p0)/(d01 + d12) + (p2 - p1)/d12)
// which is the derivative of the Barry-Goldman pyramid at t1. For the end of a
// segment p0 -> p1 (at_end) the factor is d01 instead.
Vec3 catmull_rom_tangent(Vec3 p0, Vec3 p1, Vec3 p2, double alpha, bool at_end) {
  const double d01 = knot_step(p0, p1, alpha), d12 = knot_step(p1, p2, alpha);
  const Vec3 m = quotient(p0, p1, d01) - quotient(p0, p2, d01 + d12) + quotient(p1, p2, d12);
  return m * (at_end ? d01 : d12);
}

}  // namespace

TranslationCurve::TranslationCurve(const Track& track, TranslationMode mode, TangentMode tangents)
    : track_(track), mode_(mode) {
  const std::size_t n = track.size();
  auto key = [&](std::size_t i) { return track.position(i); };
  if (n == 1) {
    segments_.push_back({key(0), {}, {}, {}});
    return;
  }
  const double alpha = alpha_of(mode);
  // Reflected phantoms: the end tangent is then the one of the mirror image.
  const Vec3 before = key(0) * 2 - key(1);
  const Vec3 after = key(n - 1) * 2 - key(n - 2);
  auto point = [&](std::size_t i) { return i == 0 ? before : i > n ? after : key(i - 1); };
  // A segment between equal keys stays put (its knot step is 0: no tangent).
  auto stays = [&](std::size_t i) { return alpha > 0 && length(key(i + 1) - key(i)) == 0; };
  // Tangents in u at each key: out[i] of segment i at its start, in[i] of segment
  // i - 1 at its end (point(i + 1) is key i).
  std::vector<Vec3> out(n), in(n);
  for (std::size_t i = 0; i < n; ++i) {
    out[i] = catmull_rom_tangent(point(i), point(i + 1), point(i + 2), alpha, false);
    in[i] = catmull_rom_tangent(point(i), point(i + 1), point(i + 2), alpha, true);
  }
  if (tangents == TangentMode::time && mode != TranslationMode::linear) {
    const auto duration = [&](std::size_t i) { return track.time(i + 1) - track.time(i); };
    for (std::size_t i = 1; i + 1 < n; ++i) {
      const double before_h = duration(i - 1), after_h = duration(i);
      Vec3 velocity;
      if (mode == TranslationMode::catmull_rom) {
        velocity = (key(i) - key(i - 1)) * (1 / before_h) -
                   (key(i + 1) - key(i - 1)) * (1 / (before_h + after_h)) +
                   (key(i + 1) - key(i)) * (1 / after_h);
      } else {
        velocity = (in[i] + out[i]) * (1 / (before_h + after_h));
      }
      out[i] = velocity * after_h;
      in[i] = velocity * before_h;
    }
  }
  segments_.reserve(n - 1);
  for (std::size_t i = 0; i + 1 < n; ++i) {
    const Vec3 p1 = key(i), p2 = key(i + 1);
    Cubic c;
    c.c0 = p1;
    if (mode == TranslationMode::linear) {
      c.c1 = p2 - p1;
    } else if (!stays(i)) {
      const Vec3 m1 = out[i], m2 = in[i + 1];
      // Hermite p1, m1, p2, m2 in the power basis.
      c.c1 = m1;
      c.c2 = (p2 - p1) * 3 - m1 * 2 - m2;
      c.c3 = (p1 - p2) * 2 + m1 + m2;
    }
    segments_.push_back(c);
  }
}

Vec3 TranslationCurve::position(std::size_t segment, double u) const {
  // The keys as written: the cubic reproduces them only up to rounding.
  if (u == 0 || track_.size() == 1) return track_.position(segment);
  if (u == 1) return track_.position(segment + 1);
  if (mode_ == TranslationMode::linear) {
    return lerp(track_.position(segment), track_.position(segment + 1), u);
  }
  const Cubic& c = segments_[segment];
  return c.c0 + (c.c1 + (c.c2 + c.c3 * u) * u) * u;
}

Vec3 TranslationCurve::derivative(std::size_t segment, double u) const {
  const Cubic& c = segments_[segment];
  return c.c1 + (c.c2 * 2 + c.c3 * (3 * u)) * u;
}

const std::vector<std::pair<std::string, TranslationMode>>& translation_mode_words() {
  static const std::vector<std::pair<std::string, TranslationMode>> words{
      {"linear", TranslationMode::linear},
      {"catmull-rom", TranslationMode::catmull_rom},
      {"centripetal", TranslationMode::centripetal},
      {"chordal", TranslationMode::chordal}};
  return words;
}

}  // namespace keyframe
