// Paths as the run names its files, and the errors that name them.
#include "keyframe/base/file_paths.hpp"

#include <cerrno>
#include <cstring>
#include <filesystem>

namespace keyframe {

std::runtime_error system_error(const std::string& what, const std::string& path) {
  return std::runtime_error(what + " '" + path + "': " + std::strerror(errno));
}

std::string name_part(const std::string& path) {
  const std::size_t slash = path.rfind('/');
  return slash == std::string::npos ? path : path.substr(slash + 1);
}

std::string prefix_directory(std::string_view prefix) {
  const std::size_t slash = prefix.rfind('/');
  if (slash == std::string_view::npos) return ".";
  if (slash == 0) return "/";
  return std::string(prefix.substr(0, slash));
}

bool same_file(const std::string& a, const std::string& b) {
  namespace fs = std::filesystem;
  std::error_code error;
  if (fs::equivalent(a, b, error)) return true;
  const fs::path ca = fs::weakly_canonical(fs::absolute(a, error), error);
  if (error) return false;
  const fs::path cb = fs::weakly_canonical(fs::absolute(b, error), error);
  return !error && ca == cb;
}

void create_directories(const std::string& directory) {
  std::error_code error;
  std::filesystem::create_directories(directory, error);
  if (error) {
    throw std::runtime_error("cannot create directory '" + directory + "': " + error.message());
  }
}

}  // namespace keyframe
