// A camera path keyed by the user (--camera path:FILE): lines `t, x, y, z`, with the
// syntax, comments and messages of keyframe files (docs/file-format.md).
//
// Raw -> validated -> sampled, as for the object: parse_camera_keys() (input/camera_keys.hpp) reads the text
// (positions with their columns), build_camera_path() applies the track rules (times
// strictly increasing, every number within 1e9) and returns the path, which
// position() samples.
#pragma once

#include <memory>
#include <optional>
#include <string_view>

#include "keyframe/base/diagnostics.hpp"
#include "keyframe/base/math.hpp"
#include "keyframe/camera/camera_target.hpp"
#include "keyframe/input/raw_keyframes.hpp"
#include "keyframe/input/track.hpp"
#include "keyframe/motion/interpolate.hpp"
#include "keyframe/motion/translation_curve.hpp"

namespace keyframe {

class CameraPath {
 public:
  // The camera's location at time t: the keys at their times, the `mode` curve between
  // them with u linear in t, and held at the first key before it and at the last
  // after it.
  Vec3 position(double t) const;
  const Track& keys() const { return *keys_; }

 private:
  friend std::optional<CameraPath> build_camera_path(const RawKeyframes&, TranslationMode,
                                                     Diagnostics&);
  CameraPath(std::unique_ptr<const Track> keys, TranslationMode mode);

  // On the heap: the curve refers to it, and a CameraPath may move.
  std::unique_ptr<const Track> keys_;
  TranslationCurve curve_;
};

// Checks the keys (at least one; the rules of build_track) and builds the path, or
// reports every problem and returns nothing.
std::optional<CameraPath> build_camera_path(const RawKeyframes& raw, TranslationMode mode,
                                            Diagnostics& diagnostics);

// A camera key inside a member's bounding sphere (of its radius about its origin at the
// key's time; every member, framed or not) is an error at that key's line, naming the
// member when the target has more than one.
void check_camera_keys_clear(const RawKeyframes& raw, const CameraPath& path,
                             const CameraTarget& target, Diagnostics& diagnostics);
// One object of `radius`.
void check_camera_keys_clear(const RawKeyframes& raw, const CameraPath& path,
                             const Interpolator& object, double radius, Diagnostics& diagnostics);

}  // namespace keyframe
