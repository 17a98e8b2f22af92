// Rollback: what a run made, to take away again should it fail part-way.
#pragma once

#include <string>
#include <vector>

namespace keyframe {

// The files and directories a run made that were not there before it, to remove should
// it fail part-way, so that a failed run leaves nothing of its own behind. (The frames
// are FrameWriter's to remove: a million names need not be kept.)
class CreatedPaths {
 public:
  // create_directories() (base/file_paths.hpp), noting each directory it makes.
  void create_directories(const std::string& directory);
  // Notes `path` as made by this run when it does not exist yet: call before making it.
  void note_if_new(const std::string& path);
  // Removes the files noted, then the directories, deepest first, each only while it is
  // empty. Failures are ignored: the run is failing already.
  void remove() noexcept;

 private:
  std::vector<std::string> files_, directories_;
};

}  // namespace keyframe
