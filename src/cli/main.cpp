// keyframe: the command line (command_line.cpp), then run_animation(); a run with no
// outputs is the viewer's, which is a program of its own (keyframe-view, beside this
// one), so that keyframe links no window library.

#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <iostream>
#include <string>
#include <system_error>

#include "command_line.hpp"
#include "keyframe/run/run_animation.hpp"

namespace {

// Runs keyframe-view from this program's folder with the same arguments: it reads
// them again, loads the animation (reporting input errors before any window opens)
// and shows it. Returns only when it cannot be started.
int start_viewer(char** argv) {
  namespace fs = std::filesystem;
  std::error_code error;
  const fs::path exe = fs::read_symlink("/proc/self/exe", error);
  const std::string viewer = (exe.parent_path() / "keyframe-view").string();
  std::string reason;
  if (error || !fs::exists(viewer, error)) {
    reason = "the viewer, keyframe-view, is not built: make view builds it";
  } else {
    ::execv(viewer.c_str(), argv);
    reason = "cannot start " + viewer + ": " + std::strerror(errno);
  }
  std::cerr << "keyframe: error: cannot open a window (" << reason
            << "): give OUTPREFIX to write POV-Ray scenes, or --gltf FILE.glb\n";
  return keyframe::kExitInputError;
}

}  // namespace

int main(int argc, char** argv) {
  keyframe::AnimationOptions options;
  if (const auto status = keyframe::cli::parse_command_line(argc, argv, options)) return *status;
  if (options.shows_viewer()) return start_viewer(argv);
  return keyframe::run_animation(options, std::cerr);
}
