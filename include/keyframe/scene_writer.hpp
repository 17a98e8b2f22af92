// POV-Ray scene text for one frame.
#pragma once

#include <cstdint>
#include <string>

#include "keyframe/camera.hpp"
#include "keyframe/interpolate.hpp"

namespace keyframe {

// Digits after the decimal point of every number written to a scene. Matrix entries
// are in [-1, 1], so this keeps them within 5e-11 of the computed value.
constexpr int kSceneDecimals = 10;

// The one way a number is written to a scene: fixed-point with kSceneDecimals
// decimals, trailing zeros dropped ("0.5", "2", "-0.125"), -0 written as 0.
// A value that is not finite is a bug upstream: it throws std::logic_error rather
// than write a scene POV-Ray would misread.
void append_number(std::string& out, double value);
std::string format_number(double value);

// What stays the same in every frame of an animation.
struct SceneSettings {
  std::string template_include;  // as written in #include "...", relative to the frame
  CameraRig camera;
  CameraSettings camera_settings;
  PathBounds path;
  std::uint64_t frame_count = 1;
};

struct FrameState {
  std::uint64_t index = 0;
  double time = 0;  // s
  Pose pose;
};

// The whole scene file of one frame, replacing the contents of `out`.
void write_scene(std::string& out, const SceneSettings& settings, const FrameState& frame);

// POV-Ray `matrix` triples for a pose: images of x, y, z, then the translation.
struct PovMatrix {
  double v[12];
};
PovMatrix pov_matrix(const Pose& pose);

}  // namespace keyframe
