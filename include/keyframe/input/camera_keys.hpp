// Camera keys (--camera path:FILE), as written: lines `t, x, y, z`, with the syntax,
// comments and messages of keyframe files (docs/file-format.md). camera/camera_path.hpp
// builds the path from them.
#pragma once

#include <string_view>

#include "keyframe/base/diagnostics.hpp"
#include "keyframe/input/raw_keyframes.hpp"

namespace keyframe {

// The camera keys as written, as keyframes without a rotation (axis (0, 0, 0), theta
// 0), so that they obey the same rules and give the same messages.
RawKeyframes parse_camera_keys(std::string_view text, Diagnostics& diagnostics);

}  // namespace keyframe
