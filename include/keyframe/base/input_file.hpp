// Reading an input file whole: the keyframes, a table, a template.
#pragma once

#include <string>

namespace keyframe {

// Whole contents of a file, or of standard input for "-"; throws std::runtime_error.
std::string read_input(const std::string& path);

}  // namespace keyframe
