// The frame manifest: what a run wrote beside its frames, for the tools that render,
// encode and lay out those frames (docs/frame-manifest.md).
//
// The tools read the frames' names from it rather than rebuild them, so that the
// naming rule (frame_files.hpp) is written down here once for each language that
// applies it: a printf pattern (Python, bash, ffmpeg) and a POV-Ray expression (the
// render driver's #include).
#pragma once

#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

namespace keyframe {

struct FrameManifest {
  std::string prefix;  // OUTPREFIX, as given (its directory part is not written)
  std::uint64_t frames = 0;
  int digits = 4;
  int subframes = 1;  // --motion-blur N; 1 is none
  double shutter = 0.5;
  double fps = 30;
  double t0 = 0;  // s: frame 0's time
  int width = 640, height = 480;
  std::vector<std::string> templates;  // include files beside the frames, by name
};

// PREFIX + "frames.txt" ("out/f_" -> "out/f_frames.txt"): no digits follow the
// prefix, so it is never taken for a frame (is_frame_file_name) nor removed as a stale
// one, and each prefix in a folder has its own.
std::string frame_manifest_path(std::string_view prefix);

// The manifest's text: "key=value" lines, with a comment line first.
// Throws std::runtime_error when the prefix holds a line break (one line a value).
std::string frame_manifest_text(const FrameManifest& manifest);

// printf patterns of the frames' file names (the prefix's name part, '%' doubled),
// e.g. "f_%04d.pov", "f_%04d_s%02d.pov", "f_%04d.png".
std::string scene_pattern(std::string_view prefix, int digits);
std::string subframe_scene_pattern(std::string_view prefix, int digits);
std::string image_pattern(std::string_view prefix, int digits);

}  // namespace keyframe
