// Rollback: what a run made, removed should it fail part-way.
#include "keyframe/base/created_paths.hpp"

#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <filesystem>

#include "keyframe/base/file_paths.hpp"

namespace keyframe {

void CreatedPaths::create_directories(const std::string& directory) {
  // The missing ancestors, outermost first.
  std::vector<std::string> missing;
  std::error_code error;
  for (std::filesystem::path p = directory; !p.empty() && !std::filesystem::exists(p, error);
       p = p.parent_path()) {
    missing.push_back(p.string());
    if (p == p.parent_path()) break;
  }
  keyframe::create_directories(directory);
  directories_.insert(directories_.end(), missing.rbegin(), missing.rend());
}

void CreatedPaths::note_if_new(const std::string& path) {
  struct stat info;
  if (::lstat(path.c_str(), &info) != 0 && errno == ENOENT) files_.push_back(path);
}

void CreatedPaths::remove() noexcept {
  for (const std::string& file : files_) ::unlink(file.c_str());
  for (auto it = directories_.rbegin(); it != directories_.rend(); ++it) ::rmdir(it->c_str());
  files_.clear();
  directories_.clear();
}

}  // namespace keyframe
