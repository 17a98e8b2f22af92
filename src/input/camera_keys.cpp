// Camera keys (--camera path:FILE): read like the keyframes, without a rotation.
#include "keyframe/input/camera_keys.hpp"

#include "line_parser.hpp"

namespace keyframe {

RawKeyframes parse_camera_keys(std::string_view text, Diagnostics& diagnostics) {
  static const char* const kNames[4] = {"t", "x", "y", "z"};
  static const internal::LineFormat kFormat{4, kNames, "t, x, y, z", "a camera key"};
  // No rotation: the axis fields stay (0, 0, 0) and theta 0, which build_track takes as
  // "no rotation" and never reports.
  return internal::parse_key_records(text, kFormat, diagnostics);
}

}  // namespace keyframe
