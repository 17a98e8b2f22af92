// Paths as the run names its files, and the errors that name them.
#pragma once

#include <stdexcept>
#include <string>
#include <string_view>

namespace keyframe {

// Directory part of the prefix ("out/anim_" -> "out", "anim_" -> ".").
std::string prefix_directory(std::string_view prefix);

// What follows the last '/' ("out/anim_" -> "anim_", "anim_" -> "anim_").
std::string name_part(const std::string& path);

// True when the two paths name one file: the same path once made absolute and
// resolved (neither need exist), or the same file under two names (a hard link).
bool same_file(const std::string& a, const std::string& b);

// Creates a directory and its parents; throws std::runtime_error on failure.
void create_directories(const std::string& directory);

// An error naming `path`, with strerror(errno).
std::runtime_error system_error(const std::string& what, const std::string& path);

}  // namespace keyframe
