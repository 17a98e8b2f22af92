// `P` in the viewer: POV-Ray's own frame of the moment shown. The scene keyframe would
// write for that time (the same writer, output/scene_writer.hpp) goes to a temporary
// folder with the template, every object's `pov` include (and the trail), and POV-Ray renders it there in the
// background while the window goes on; its progress and then its picture come back
// through poll().
#pragma once

#include <sys/types.h>

#include <optional>
#include <string>

#include "keyframe/view/viewed_animation.hpp"
#include "png_image.hpp"

namespace keyframe::view {

class PovraySnapshot {
 public:
  PovraySnapshot() = default;
  ~PovraySnapshot();
  PovraySnapshot(const PovraySnapshot&) = delete;
  PovraySnapshot& operator=(const PovraySnapshot&) = delete;

  // Starts rendering the scene at t at width x height (any render before is stopped).
  // Returns false, with error(), when it cannot start (no povray on PATH, say).
  bool start(ViewedAnimation& animation, double t, bool trail, int width, int height);
  // Stops a render in progress and forgets its picture.
  void cancel();

  enum class State { idle, rendering, done, failed };
  // Reads POV-Ray's progress and, once it has exited, its picture or its error.
  State poll();
  double progress() const { return progress_; }  // 0 to 1 while rendering
  double time() const { return time_; }
  const std::string& error() const { return error_; }
  // The picture, once done (then taken: the state goes back to idle).
  RgbaImage take_picture();

 private:
  void clean_up();

  pid_t pid_ = -1;
  int output_fd_ = -1;  // POV-Ray's standard error, where it reports progress
  std::string folder_, log_;
  State state_ = State::idle;
  double progress_ = 0;
  double time_ = 0;
  std::string error_;
  RgbaImage picture_;
};

}  // namespace keyframe::view
