// Which options go together: an option that would do nothing in the chosen mode, or
// two that cannot both hold, is a mistake worth hearing of before anything runs.
#pragma once

#include <string>

#include "keyframe/load/animation_options.hpp"

namespace keyframe {

// Which of the options the rules look at were given on the command line (a default
// value is not a choice).
struct GivenOptions {
  bool framing = false;
  bool camera_direction = false;
  bool camera_smooth = false;
  bool tangents = false;
  bool shutter = false;
  bool gltf = false;
  bool gltf_mesh = false;
  bool gltf_bake = false;
  bool screenshot = false;
  bool at = false;
  bool at_frame = false;
  bool background = false;
  std::string camera_word = "frame";  // --camera as typed, for the messages
};

// The first rule `options`, as parsed, breaks: its message (for "keyframe: error: "),
// or "" when they go together. In order:
// - --framing with --camera fixed; --camera-direction beside chase or path;
//   --camera-smooth beside track, fixed or path;
// - --tangents time where no curve has tangents (linear with slerp);
// - --shutter without --motion-blur; --motion-blur with nothing to blur (no OUTPREFIX,
//   unless --check);
// - --poses and --keys both to standard output;
// - --gltf-mesh without --gltf or the viewer; --gltf-bake without --gltf;
// - --screenshot, --at, --at-frame beside an output (they are the viewer's); --at with
//   --at-frame; --background without --screenshot;
// - --trail with outputs but no OUTPREFIX (unless --check).
std::string option_rule_violation(const AnimationOptions& options, const GivenOptions& given);

}  // namespace keyframe
