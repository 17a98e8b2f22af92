// The rules of which options go together.
#include "keyframe/cli/option_rules.hpp"

#include <string>
#include <utility>

namespace keyframe {

namespace {

// An option that would do nothing in the chosen mode.
std::string misplaced(const AnimationOptions& options, const GivenOptions& given) {
  const CameraMode mode = options.camera.mode;
  if (given.framing && mode == CameraMode::fixed) {
    return "--framing applies to every --camera mode but fixed, which shows the whole path";
  }
  if (given.camera_direction && mode != CameraMode::frame && mode != CameraMode::track &&
      mode != CameraMode::fixed) {
    return "--camera-direction applies to --camera frame, track and fixed, not " +
           given.camera_word;
  }
  if (given.camera_smooth && mode != CameraMode::frame && mode != CameraMode::chase) {
    return "--camera-smooth applies to --camera frame and chase, not " + given.camera_word;
  }
  if (given.tangents && options.interpolation.tangents == TangentMode::time &&
      options.interpolation.translation == TranslationMode::linear &&
      options.interpolation.rotation == RotationMode::slerp) {
    return "--tangents time shapes a smooth curve: give --translation catmull-rom, centripetal "
           "or chordal, or --rotation bezier or squad (linear and slerp have no tangents)";
  }
  if (given.shutter && !options.blur.enabled()) {
    return "--shutter is the motion blur's: give --motion-blur N (2 to " +
           std::to_string(kMaxSubframes) + ") too";
  }
  if (options.blur.enabled() && options.output_prefix.empty() && !options.check) {
    if (options.shows_viewer()) {
      return "--motion-blur writes sub-frame scenes beside the frames: give OUTPREFIX (the "
             "viewer shows each moment sharp)";
    }
    return "--motion-blur writes sub-frame scenes beside the frames: give OUTPREFIX (--poses "
           "and --gltf take the frames' own times)";
  }
  return {};
}

}  // namespace

std::string option_rule_violation(const AnimationOptions& options, const GivenOptions& given) {
  if (std::string message = misplaced(options, given); !message.empty()) return message;
  if (options.poses_path == "-" && options.keys_path == "-") {
    return "--poses and --keys cannot both write to standard output";
  }
  if (given.gltf_mesh && !given.gltf && !options.shows_viewer()) {
    return "--gltf-mesh shapes the --gltf asset or the viewer's object: give --gltf FILE.glb "
           "too, or leave out the outputs to watch it";
  }
  if (given.gltf_bake && !given.gltf) {
    return "--gltf-bake shapes the --gltf asset: give --gltf FILE.glb too";
  }
  if (!options.shows_viewer()) {
    for (const auto& [given_here, name] :
         {std::pair{given.screenshot, "--screenshot"}, std::pair{given.at, "--at"},
          std::pair{given.at_frame, "--at-frame"}, std::pair{given.background, "--background"}}) {
      if (given_here) {
        return std::string(name) +
               " is the viewer's: leave out OUTPREFIX, --gltf, --poses, --keys and --check";
      }
    }
  }
  if (given.at && given.at_frame) return "give --at or --at-frame, not both";
  if (given.background && !given.screenshot) {
    return "--background is the --screenshot's: give --screenshot FILE.png too";
  }
  if (options.output_prefix.empty() && options.gltf_path.empty() && !options.check &&
      !options.shows_viewer()) {
    return "--poses and --keys go with the frames or the asset: give OUTPREFIX or --gltf too";
  }
  if (options.output_prefix.empty() && options.trail && !options.check && !options.shows_viewer()) {
    return "--trail draws the path in the frames: give OUTPREFIX";
  }
  return {};
}

}  // namespace keyframe
