// Paths as the run names its files (base/file_paths.hpp).
#include <gtest/gtest.h>

#include "keyframe/base/file_paths.hpp"

namespace keyframe {
namespace {

TEST(FilePaths, DirectoryOfThePrefix) {
  EXPECT_EQ(prefix_directory("out/anim_"), "out");
  EXPECT_EQ(prefix_directory("anim_"), ".");
  EXPECT_EQ(prefix_directory("a/b/"), "a/b");
  EXPECT_EQ(prefix_directory("/frame"), "/");
}

}  // namespace
}  // namespace keyframe
