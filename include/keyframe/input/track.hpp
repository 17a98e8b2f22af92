// The validated, immutable form of a keyframe file: what interpolation samples.
// Only build_track() makes one, so a Track in hand always obeys the rules listed
// above build_track() in src/input/track_builder.cpp.
#pragma once

#include <optional>
#include <vector>

#include "keyframe/base/diagnostics.hpp"
#include "keyframe/base/math.hpp"
#include "keyframe/input/raw_keyframes.hpp"

namespace keyframe {

enum class AngleUnit { degrees, radians };

// How the smooth curves' tangents at a key treat the keys' times (--tangents):
// - keys: as the curves are defined, in the segment parameter u: smooth in u, so with
//   keys unevenly spaced in time the velocity in time jumps at a key by the ratio of
//   the neighbouring durations;
// - time: scaled by those durations, so that velocity and angular velocity are
//   continuous in time at every key (translation_curve.hpp, rotation_curve.hpp).
enum class TangentMode { keys, time };

// The largest |t| (seconds), |x|, |y|, |z| (scene units) and |theta| (degrees, or
// radians) a track may have.
constexpr double kMaxMagnitude = 1e9;
// With spins, the most whole turns between two keys about one axis.
constexpr int kMaxSpinTurns = 1000;

struct TrackOptions {
  AngleUnit angle_unit = AngleUnit::degrees;
  // Interpolate angles as written between keys about the same axis (720 degrees is
  // two turns). Without it, such keys more than 180 degrees apart get a warning.
  bool spins = false;
};

class Track {
 public:
  std::size_t size() const { return times_.size(); }
  double time(std::size_t i) const { return times_[i]; }
  const Vec3& position(std::size_t i) const { return positions_[i]; }
  // Unit quaternion of key i, as converted from its axis/angle (no hemisphere
  // change: q and -q are the same rotation, and interpolation picks the arc).
  const Quat& orientation(std::size_t i) const { return orientations_[i]; }
  // The key's rotation as written: unit axis ((0, 0, 0) for no rotation) and angle in
  // radians, not reduced (so 720 degrees stays two turns).
  const Vec3& axis(std::size_t i) const { return axes_[i]; }
  double angle(std::size_t i) const { return angles_[i]; }
  double start_time() const { return times_.front(); }
  double end_time() const { return times_.back(); }
  const std::vector<double>& times() const { return times_; }

 private:
  friend std::optional<Track> build_track(const RawKeyframes&, const TrackOptions&, Diagnostics&);
  Track() = default;

  std::vector<double> times_;
  std::vector<Vec3> positions_;
  std::vector<Quat> orientations_;
  std::vector<Vec3> axes_;
  std::vector<double> angles_;
};

// True when two unit axes are the same direction (up to rounding of their
// normalisation); a zero axis is the same as no other.
bool same_axis(Vec3 a, Vec3 b);

// Checks `raw` against the track rules; on success returns the track, otherwise
// reports every broken rule to `diagnostics` and returns nothing.
std::optional<Track> build_track(const RawKeyframes& raw, const TrackOptions& options,
                                 Diagnostics& diagnostics);

}  // namespace keyframe
