// Rollback (base/created_paths.hpp): what a run made, and only that, removed.
#include <gtest/gtest.h>

#include <filesystem>

#include "keyframe/base/atomic_write.hpp"
#include "keyframe/base/created_paths.hpp"
#include "temp_folder.hpp"

namespace keyframe {
namespace {

namespace fs = std::filesystem;

using CreatedPathsTest = test::TempFolderTest;

TEST_F(CreatedPathsTest, RemovesWhatTheRunMadeAndNothingElse) {
  write_file_if_changed(path("old.txt"), "old");
  CreatedPaths created;
  created.create_directories(path("new/deeper"));
  created.create_directories(path("new/other"));
  created.note_if_new(path("old.txt"));
  created.note_if_new(path("new/deeper/made.txt"));
  write_file_if_changed(path("new/deeper/made.txt"), "made");
  write_file_if_changed(path("old.txt"), "replaced");
  fs::create_directories(dir_ / "new" / "other" /
                         "theirs");  // not this run's: kept, and its parents
  created.remove();
  EXPECT_EQ(contents(path("old.txt")), "replaced");
  EXPECT_FALSE(fs::exists(path("new/deeper")));
  EXPECT_TRUE(fs::exists(path("new/other/theirs")));
}

}  // namespace
}  // namespace keyframe
