// Validation stage: RawKeyframes -> Track.
#include <cmath>
#include <string>

#include "keyframe/base/number_format.hpp"
#include "keyframe/input/track.hpp"

namespace keyframe {

namespace {

// The axis scaled to length 1. Dividing by the largest component first keeps the
// squares from under- or overflowing, so 1e-300 and 1e300 axes normalise exactly
// like unit ones. A division, not a product with 1 / largest: for a subnormal
// component (1.5e-323) the reciprocal overflows to inf. The caller has ruled out the
// zero axis.
Vec3 unit_axis(Vec3 a) {
  const double largest = std::fmax(std::fabs(a.x), std::fmax(std::fabs(a.y), std::fabs(a.z)));
  const Vec3 scaled{a.x / largest, a.y / largest, a.z / largest};
  return scaled * (1.0 / length(scaled));
}

// theta as radians in (-4 pi, 4 pi). The quaternion has period 720 degrees, so
// reducing first changes nothing but keeps sin/cos exact for huge angles (fmod is exact).
double reduced_radians(double theta, AngleUnit unit) {
  // fmod only where it changes something: it is the slowest step of a key.
  if (unit == AngleUnit::degrees) {
    return degrees_to_radians(std::fabs(theta) < 720 ? theta : std::fmod(theta, 720.0));
  }
  return std::fabs(theta) < 4 * kPi ? theta : std::fmod(theta, 4 * kPi);
}

double as_radians(double theta, AngleUnit unit) {
  return unit == AngleUnit::degrees ? degrees_to_radians(theta) : theta;
}

// Keys about one axis more than 180 degrees apart as written: shortest-arc
// interpolation turns the other way, which may not be what was meant.
void warn_about_long_turns(const RawKeyframes& raw, const Track& track, Diagnostics& diagnostics) {
  for (std::size_t i = 1; i < track.size(); ++i) {
    if (!same_axis(track.axis(i - 1), track.axis(i))) continue;
    const double turn = std::fabs(track.angle(i) - track.angle(i - 1)) * (180.0 / kPi);
    if (!(turn > 180)) continue;
    const double remainder = std::fmod(turn, 360.0);
    const double shorter = std::fmin(remainder, 360.0 - remainder);
    diagnostics.warning(raw.keys[i].position_of(kAngle),
                        "the keys on lines " + std::to_string(raw.keys[i - 1].line) + " and " +
                            std::to_string(raw.keys[i].line) + " are " + message_number(turn) +
                            " degrees apart about the same axis; the shorter way (" +
                            format_number(shorter) +
                            " degrees) is taken. Use --spins to turn as written");
  }
}

void check_spin_sizes(const RawKeyframes& raw, const Track& track, Diagnostics& diagnostics) {
  for (std::size_t i = 1; i < track.size(); ++i) {
    if (!same_axis(track.axis(i - 1), track.axis(i))) continue;
    const double turns = std::fabs(track.angle(i) - track.angle(i - 1)) / (2 * kPi);
    if (!(turns > kMaxSpinTurns + 1e-9)) continue;  // 360000 degrees is 1000 turns, rounded
    diagnostics.error(raw.keys[i].position_of(kAngle),
                      "the keys on lines " + std::to_string(raw.keys[i - 1].line) + " and " +
                          std::to_string(raw.keys[i].line) + " are " + message_number(turns) +
                          " turns apart: with --spins, at most " + std::to_string(kMaxSpinTurns) +
                          " turns between two keys");
  }
}

}  // namespace

bool same_axis(Vec3 a, Vec3 b) {
  // Both normalised: equal directions have a dot product of 1 to within rounding.
  constexpr double kSameAxisSlack = 1e-12;
  const bool zero = (a.x == 0 && a.y == 0 && a.z == 0) || (b.x == 0 && b.y == 0 && b.z == 0);
  return !zero && dot(a, b) > 1 - kSameAxisSlack;
}

// The rules a valid track obeys:
// 1. It has at least one key (one key is a still: one frame).
// 2. Key times increase strictly: t_i > t_{i-1}.
// 3. A rotation axis of (0, 0, 0) comes only with theta = 0 (no rotation); any other
//    axis is normalised here, whatever its length.
// 4. Every number is finite (the parser already refuses anything else).
// 5. Times, coordinates and angles are within +-kMaxMagnitude, so that every sum,
//    product and distance computed from them (Catmull-Rom tangents, arc lengths, camera
//    distance, frame counts, turns between keys) stays finite; POV-Ray's own precision
//    gives out long before. (An angle of 1e9 degrees is still exact to 1.2e-7 degrees.)
// 6. With --spins, consecutive keys about one axis turn by at most kMaxSpinTurns
//    whole turns: each half turn becomes a piece of the rotation curve, and a huge
//    angle would ask for more pieces than memory holds.
// Every key that breaks a rule is reported, not just the first.
std::optional<Track> build_track(const RawKeyframes& raw, const TrackOptions& options,
                                 Diagnostics& diagnostics) {
  const std::size_t errors_before = diagnostics.error_count();
  if (raw.keys.empty()) {
    diagnostics.error(
        {1, 1}, std::string(raw.line_count == 0 ? "the input is empty"
                                                : "no keyframes, only blank lines and comments") +
                    ": expected lines of 't, x, y, z, xa, ya, za, theta'");
    return std::nullopt;
  }
  Track track;
  track.times_.reserve(raw.keys.size());
  track.positions_.reserve(raw.keys.size());
  track.orientations_.reserve(raw.keys.size());
  track.axes_.reserve(raw.keys.size());
  track.angles_.reserve(raw.keys.size());
  for (std::size_t i = 0; i < raw.keys.size(); ++i) {
    const RawKey& key = raw.keys[i];
    const auto& v = key.value;
    if (i > 0 && !(v[kTime] > raw.keys[i - 1].value[kTime])) {
      const RawKey& previous = raw.keys[i - 1];
      diagnostics.error(key.position_of(kTime),
                        "time " + message_number(v[kTime]) + " is not after the time " +
                            message_number(previous.value[kTime]) + " of the key on line " +
                            std::to_string(previous.line) + ": key times must increase");
    }
    for (int field : {kTime, kX, kY, kZ, kAngle}) {
      if (std::fabs(v[field]) > kMaxMagnitude) {
        const char* what = field == kTime ? "times" : field == kAngle ? "angles" : "coordinates";
        diagnostics.error(key.position_of(field), std::string(field_name(field)) + " is " +
                                                      message_number(v[field]) + ": " + what +
                                                      " must be within -1e9 and 1e9");
      }
    }
    const Vec3 axis{v[kAxisX], v[kAxisY], v[kAxisZ]};
    const bool zero_axis = axis.x == 0 && axis.y == 0 && axis.z == 0;
    Quat orientation;  // identity
    Vec3 unit{0, 0, 0};
    if (zero_axis) {
      if (v[kAngle] != 0) {
        diagnostics.error(key.position_of(kAxisX),
                          "rotation axis is (0, 0, 0) but theta is " + message_number(v[kAngle]) +
                              ": give a direction for the axis, or theta 0 for no rotation");
      }
    } else {
      unit = unit_axis(axis);
      orientation = quat_from_axis_angle(unit, reduced_radians(v[kAngle], options.angle_unit));
    }
    track.times_.push_back(v[kTime]);
    track.positions_.push_back({v[kX], v[kY], v[kZ]});
    track.orientations_.push_back(orientation);
    track.axes_.push_back(unit);
    track.angles_.push_back(zero_axis ? 0.0 : as_radians(v[kAngle], options.angle_unit));
  }
  if (options.spins) check_spin_sizes(raw, track, diagnostics);
  if (diagnostics.error_count() > errors_before) return std::nullopt;
  if (!options.spins) warn_about_long_turns(raw, track, diagnostics);
  return track;
}

}  // namespace keyframe
