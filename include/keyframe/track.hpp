// The validated, immutable form of a keyframe file: what interpolation samples.
// Only build_track() makes one, so a Track in hand always obeys the rules listed
// above build_track() in src/validate.cpp.
#pragma once

#include <optional>
#include <vector>

#include "keyframe/diagnostics.hpp"
#include "keyframe/math.hpp"
#include "keyframe/raw_keyframes.hpp"

namespace keyframe {

enum class AngleUnit { degrees, radians };

struct TrackOptions {
  AngleUnit angle_unit = AngleUnit::degrees;
};

class Track {
 public:
  std::size_t size() const { return times_.size(); }
  double time(std::size_t i) const { return times_[i]; }
  const Vec3& position(std::size_t i) const { return positions_[i]; }
  // Unit quaternion of key i, as converted from its axis/angle (no hemisphere
  // change: q and -q are the same rotation, and interpolation picks the arc).
  const Quat& orientation(std::size_t i) const { return orientations_[i]; }
  double start_time() const { return times_.front(); }
  double end_time() const { return times_.back(); }
  const std::vector<double>& times() const { return times_; }

 private:
  friend std::optional<Track> build_track(const RawKeyframes&, const TrackOptions&, Diagnostics&);
  Track() = default;

  std::vector<double> times_;
  std::vector<Vec3> positions_;
  std::vector<Quat> orientations_;
};

// Checks `raw` against the track rules; on success returns the track, otherwise
// reports every broken rule to `diagnostics` and returns nothing.
std::optional<Track> build_track(const RawKeyframes& raw, const TrackOptions& options,
                                 Diagnostics& diagnostics);

}  // namespace keyframe
