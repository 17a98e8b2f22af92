// What the command line asks of a run: the inputs, how to interpolate, frame and
// film them, and which outputs to write.
#pragma once

#include <cstdint>
#include <optional>
#include <string>

#include "keyframe/camera/camera.hpp"
#include "keyframe/input/track.hpp"
#include "keyframe/motion/interpolate.hpp"
#include "keyframe/motion/motion_blur.hpp"

namespace keyframe {

// The documented limit on frames per run; --max-frames raises it. 1,000,000 frames
// is over nine hours at 30 fps, far past any render queue: a count above it is
// almost always a unit mistake (milliseconds for seconds).
constexpr std::uint64_t kDefaultMaxFrames = 1'000'000;

struct AnimationOptions {
  std::string input_path;     // "-" for standard input
  std::string output_prefix;  // "": no frames (with --gltf alone)
  std::string template_path;
  double fps = 30;
  std::uint64_t max_frames = kDefaultMaxFrames;
  TrackOptions track;
  InterpolationOptions interpolation;  // its ease comes from ease_spec
  std::string ease_spec = "linear";    // --ease: a CSS timing, or table:FILE
  bool check = false;                  // validate everything, write nothing
  bool quiet = false;                  // leave warnings out
  bool werror = false;                 // treat warnings as errors
  bool progress = false;               // show a progress line (standard error is a terminal)
  bool trail = false;                  // --trail: write the path's include, frames include it
  CameraSettings camera;
  MotionBlur blur;             // --motion-blur, --shutter: sub-frame scenes beside the frames
  std::string camera_path;     // --camera path:FILE: the FILE
  std::string camera_object;   // --camera chase:NAME, track:NAME: the object filmed alone
  std::string poses_path;      // --poses: a CSV row a frame ("-": standard output)
  std::string keys_path;       // --keys: a CSV row a key ("-": standard output)
  std::string gltf_path;       // --gltf: the whole animation as one glTF asset (.glb, .gltf)
  std::string gltf_mesh_path;  // --gltf-mesh: the object's model in it ("": the glider)
  bool gltf_bake = false;      // --gltf-bake: every channel one key a frame

  // The live viewer (view/, docs/viewer.md): what a run with no output shows.
  std::string screenshot_path;            // --screenshot: one view, off-screen, as a PNG
  std::optional<double> at_time;          // --at: the time of that view (or the window's start)
  std::optional<std::uint64_t> at_frame;  // --at-frame: the same as a frame number
  bool transparent_background = false;    // --background transparent: the object alone, a matte

  // No frames, tables, asset or check asked for: the animation is shown in a window
  // (or, with --screenshot, drawn once off-screen).
  bool shows_viewer() const {
    return output_prefix.empty() && gltf_path.empty() && poses_path.empty() && keys_path.empty() &&
           !check;
  }
};

// Exit statuses of the command.
enum ExitStatus : int {
  kExitSuccess = 0,
  kExitInputError = 1,     // bad input, or a file that cannot be read or written
  kExitUsageError = 2,     // bad options
  kExitInternalError = 3,  // a bug in keyframe
};

}  // namespace keyframe
