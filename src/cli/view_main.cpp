// keyframe-view: the viewer program keyframe starts for a run with no outputs (it can
// be run alone, with the same arguments). The same command line, then run_viewer().

#include <iostream>

#include "command_line.hpp"
#include "keyframe/view/viewer.hpp"

int main(int argc, char** argv) {
  keyframe::AnimationOptions options;
  if (const auto status = keyframe::cli::parse_command_line(argc, argv, options)) return *status;
  return keyframe::view::run_viewer(options, std::cerr);
}
