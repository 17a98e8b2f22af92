// The keyed camera path: parse -> validate -> sample, like the object's track.
#include "keyframe/camera/camera_path.hpp"

#include <algorithm>
#include <string>
#include <vector>

#include "keyframe/motion/sampler.hpp"

namespace keyframe {

CameraPath::CameraPath(std::unique_ptr<const Track> keys, TranslationMode mode)
    : keys_(std::move(keys)), curve_(*keys_, mode) {}

Vec3 CameraPath::position(double t) const {
  const Track& keys = *keys_;
  if (keys.size() == 1 || !(t > keys.start_time())) return keys.position(0);
  if (t >= keys.end_time()) return keys.position(keys.size() - 1);
  const auto& times = keys.times();
  // The segment holding t: t_i <= t < t_{i+1}.
  const std::size_t i =
      static_cast<std::size_t>(std::upper_bound(times.begin(), times.end(), t) - times.begin()) - 1;
  return curve_.position(i, (t - times[i]) / (times[i + 1] - times[i]));
}

// The rules are the track's (track_builder.cpp): at least one key, times strictly
// increasing, every number finite and within 1e9.
std::optional<CameraPath> build_camera_path(const RawKeyframes& raw, TranslationMode mode,
                                            Diagnostics& diagnostics) {
  if (raw.keys.empty()) {
    if (!diagnostics.has_errors()) {
      diagnostics.error({1, 1}, std::string(raw.line_count == 0
                                                ? "the camera path is empty"
                                                : "no camera keys, only blank lines and comments") +
                                    ": expected lines of 't, x, y, z'");
    }
    return std::nullopt;
  }
  std::optional<Track> track = build_track(raw, TrackOptions{}, diagnostics);
  if (!track) return std::nullopt;
  return CameraPath(std::make_unique<const Track>(std::move(*track)), mode);
}

void check_camera_keys_clear(const RawKeyframes& raw, const CameraPath& path,
                             const CameraTarget& target, Diagnostics& diagnostics) {
  TargetSampler sampler(target);
  const bool several = target.members().size() > 1;
  const Track& keys = path.keys();
  for (std::size_t i = 0; i < keys.size(); ++i) {
    const std::vector<Vec3>& positions = sampler.positions(keys.time(i));
    for (std::size_t m = 0; m < positions.size(); ++m) {
      const TargetMember& member = target.members()[m];
      const double distance = length(keys.position(i) - positions[m]);
      if (distance > member.radius) continue;
      const std::string whose = several ? "object " + member.name + "'s" : "object's";
      diagnostics.error(raw.keys[i].position_of(kX),
                        "the camera key at t = " + message_number(keys.time(i)) + " s is " +
                            message_number(distance) + " from the " + whose +
                            " origin, inside its bounding sphere of radius " +
                            message_number(member.radius) + (several ? "" : " (--object-radius)") +
                            ": the camera would be inside the object");
    }
  }
}

void check_camera_keys_clear(const RawKeyframes& raw, const CameraPath& path,
                             const Interpolator& object, double radius, Diagnostics& diagnostics) {
  check_camera_keys_clear(raw, path, CameraTarget::single(object, radius), diagnostics);
}

}  // namespace keyframe
