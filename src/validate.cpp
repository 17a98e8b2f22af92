// Validation stage: RawKeyframes -> Track.
#include <cmath>
#include <string>

#include "keyframe/scene_writer.hpp"
#include "keyframe/track.hpp"

namespace keyframe {

namespace {

// The axis scaled to length 1. Dividing by the largest component first keeps the
// squares from under- or overflowing, so 1e-300 and 1e300 axes normalise exactly
// like unit ones. The caller has ruled out the zero axis.
Vec3 unit_axis(Vec3 a) {
  const double largest = std::fmax(std::fabs(a.x), std::fmax(std::fabs(a.y), std::fabs(a.z)));
  const Vec3 scaled = a * (1.0 / largest);
  return scaled * (1.0 / length(scaled));
}

// theta as radians in (-4 pi, 4 pi). The quaternion has period 720 degrees, so
// reducing first changes nothing but keeps sin/cos exact for huge angles (fmod is exact).
double reduced_radians(double theta, AngleUnit unit) {
  if (unit == AngleUnit::degrees) return degrees_to_radians(std::fmod(theta, 720.0));
  return std::fmod(theta, 4 * kPi);
}

}  // namespace

// The rules a valid track obeys:
// 1. It has at least one key (one key is a still: one frame).
// 2. Key times increase strictly: t_i > t_{i-1}.
// 3. A rotation axis of (0, 0, 0) comes only with theta = 0 (no rotation); any other
//    axis is normalised here, whatever its length.
// 4. Every number is finite (the parser already refuses anything else).
// Every key that breaks a rule is reported, not just the first.
std::optional<Track> build_track(const RawKeyframes& raw, const TrackOptions& options,
                                 Diagnostics& diagnostics) {
  const std::size_t errors_before = diagnostics.error_count();
  if (raw.keys.empty()) {
    diagnostics.error({1, 1}, std::string("no keyframes: expected lines of 't, x, y, z, xa, ya, "
                                          "za, theta'"));
    return std::nullopt;
  }
  Track track;
  track.times_.reserve(raw.keys.size());
  track.positions_.reserve(raw.keys.size());
  track.orientations_.reserve(raw.keys.size());
  for (std::size_t i = 0; i < raw.keys.size(); ++i) {
    const RawKey& key = raw.keys[i];
    const auto& v = key.value;
    if (i > 0 && !(v[kTime] > raw.keys[i - 1].value[kTime])) {
      const RawKey& previous = raw.keys[i - 1];
      diagnostics.error(key.position_of(kTime),
                        "time " + format_number(v[kTime]) + " is not after the time " +
                            format_number(previous.value[kTime]) + " of the key on line " +
                            std::to_string(previous.line) + ": key times must increase");
    }
    const Vec3 axis{v[kAxisX], v[kAxisY], v[kAxisZ]};
    const bool zero_axis = axis.x == 0 && axis.y == 0 && axis.z == 0;
    Quat orientation;  // identity
    if (zero_axis) {
      if (v[kAngle] != 0) {
        diagnostics.error(key.position_of(kAxisX),
                          "rotation axis is (0, 0, 0) but theta is " + format_number(v[kAngle]) +
                              ": give a direction for the axis, or theta 0 for no rotation");
      }
    } else {
      orientation =
          quat_from_axis_angle(unit_axis(axis), reduced_radians(v[kAngle], options.angle_unit));
    }
    track.times_.push_back(v[kTime]);
    track.positions_.push_back({v[kX], v[kY], v[kZ]});
    track.orientations_.push_back(orientation);
  }
  if (diagnostics.error_count() > errors_before) return std::nullopt;
  return track;
}

}  // namespace keyframe
