// Frame names, the frame writer, and removing an earlier run's stale frames.
#include <gtest/gtest.h>
#include <sys/stat.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>

#include "keyframe/output/frame_files.hpp"
#include "temp_folder.hpp"

namespace keyframe {
namespace {

namespace fs = std::filesystem;

TEST(FrameNames, PadToFourDigitsOrMore) {
  EXPECT_EQ(frame_number_digits(1), 4);
  EXPECT_EQ(frame_number_digits(10000), 4);  // 0000..9999
  EXPECT_EQ(frame_number_digits(10001), 5);
  EXPECT_EQ(frame_number_digits(1000001), 7);
  EXPECT_EQ(frame_path("out/anim_", 7, 4), "out/anim_0007.pov");
  EXPECT_EQ(frame_path("f", 12345, 5), "f12345.pov");
}

TEST(FrameNames, SubframesAreTheFrameNameAndTwoDigits) {
  EXPECT_EQ(subframe_path("out/anim_", 7, 4, 0), "out/anim_0007_s00.pov");
  EXPECT_EQ(subframe_path("f", 12345, 5, 63), "f12345_s63.pov");
  EXPECT_TRUE(is_frame_file_name("out/anim_", "out/anim_0007_s03.pov"));
  EXPECT_TRUE(is_frame_file_name("out/anim_", "out/anim_0007_s03.pov.tmp.Ab12yZ"));
  EXPECT_FALSE(is_frame_file_name("out/anim_", "out/anim_0007_s3.pov"));
  EXPECT_FALSE(is_frame_file_name("out/anim_", "out/anim_0007_s03.png"));
}

using FrameWriting = test::TempFolderTest;

TEST_F(FrameWriting, WritesNewKeepsUnchangedAndReplacesChanged) {
  const std::string prefix = path("f_");
  write_file_if_changed(path("f_0001.pov"), "one");
  write_file_if_changed(path("f_0002.pov"), "old two");
  const auto old_time = fs::last_write_time(path("f_0001.pov")) - std::chrono::hours(1);
  fs::last_write_time(path("f_0001.pov"), old_time);
  FrameWriter writer(prefix, 4, 4);
  // A frame that appears after the listing is still replaced, never left stale.
  write_file_if_changed(path("f_0003.pov"), "appeared");
  EXPECT_EQ(writer.write(0, "zero"), WriteResult::written);
  EXPECT_EQ(writer.write(1, "one"), WriteResult::unchanged);
  EXPECT_EQ(writer.write(2, "two"), WriteResult::written);
  EXPECT_EQ(writer.write(3, "three"), WriteResult::written);
  EXPECT_EQ(contents(path("f_0000.pov")), "zero");
  EXPECT_EQ(fs::last_write_time(path("f_0001.pov")), old_time);
  EXPECT_EQ(contents(path("f_0002.pov")), "two");
  EXPECT_EQ(contents(path("f_0003.pov")), "three");
  EXPECT_EQ(files_in_dir(), 4u);  // no temporary left
}

TEST_F(FrameWriting, WritesSubframesAsItWritesFrames) {
  write_file_if_changed(path("f_0001_s01.pov"), "one, one");
  write_file_if_changed(path("f_0001_s02.pov"), "old");
  const auto old_time = fs::last_write_time(path("f_0001_s01.pov")) - std::chrono::hours(1);
  fs::last_write_time(path("f_0001_s01.pov"), old_time);
  FrameWriter writer(path("f_"), 2, 4, 3);
  EXPECT_EQ(writer.write(1, "one"), WriteResult::written);
  EXPECT_EQ(writer.write_subframe(1, 0, "one, zero"), WriteResult::written);
  EXPECT_EQ(writer.write_subframe(1, 1, "one, one"), WriteResult::unchanged);
  EXPECT_EQ(writer.write_subframe(1, 2, "one, two"), WriteResult::written);
  EXPECT_EQ(fs::last_write_time(path("f_0001_s01.pov")), old_time);
  EXPECT_EQ(contents(path("f_0001_s00.pov")), "one, zero");
  EXPECT_EQ(contents(path("f_0001_s02.pov")), "one, two");
  EXPECT_EQ(contents(path("f_0001.pov")), "one");
  EXPECT_EQ(files_in_dir(), 4u);  // no temporary left
}

// A run that fails part-way: the frames and sub-frames it made go, those it found stay
// (replaced or not, each whole).
TEST_F(FrameWriting, RemovesTheScenesItCreated) {
  write_file_if_changed(path("f_0001.pov"), "old one");
  write_file_if_changed(path("f_0002_s00.pov"), "old two, zero");
  write_file_if_changed(path("keep.txt"), "not ours");
  FrameWriter writer(path("f_"), 4, 4, 2);
  writer.write(0, "zero");
  writer.write_subframe(0, 0, "zero, zero");
  writer.write_subframe(0, 1, "zero, one");
  writer.write(1, "one");
  writer.write(2, "two");
  writer.write_subframe(2, 0, "two, zero");
  writer.remove_created();
  EXPECT_EQ(contents(path("f_0001.pov")), "one");
  EXPECT_EQ(contents(path("f_0002_s00.pov")), "two, zero");
  EXPECT_EQ(contents(path("keep.txt")), "not ours");
  EXPECT_EQ(files_in_dir(), 3u);
}

TEST_F(FrameWriting, ReportsAMissingDirectory) {
  EXPECT_THROW(FrameWriter(path("missing/f_"), 2, 4), std::runtime_error);
}

}  // namespace
}  // namespace keyframe

namespace keyframe {
namespace {

class StaleFrames : public test::TempFolderTest {
 protected:
  void touch(const std::string& name) { std::ofstream(dir_ / name) << "x"; }
  bool exists(const std::string& name) { return std::filesystem::exists(dir_ / name); }
};

TEST_F(StaleFrames, RemovesFramesBeyondThisRunAndNothingElse) {
  for (const char* name :
       {"a_0000.pov", "a_0001.pov", "a_0001.png", "a_0002.pov", "a_0002.png", "a_00003.pov",
        "a_0002.pov.bak", "a_notes.pov", "b_0005.pov", "a_0009.txt", "default.inc",
        "a_0000.pov.tmp.Ab12yZ", "a_0007.pov.tmp.Ab12yZ", "a_0000.pov.tmp.Ab12y", "a_.pov",
        "a_0000.pov.tmp.Ab1-yZ", "b_0000.pov.tmp.Ab12yZ", "a_0000.png.tmp.Ab12yZ"}) {
    touch(name);
  }
  EXPECT_EQ(remove_stale_frames((dir_ / "a_").string(), 2, 4), 5u);
  for (const char* kept :
       {"a_0000.pov", "a_0001.pov", "a_0001.png", "a_0002.pov.bak", "a_notes.pov", "b_0005.pov",
        "a_0009.txt", "default.inc", "a_0000.pov.tmp.Ab12y", "a_.pov", "a_0000.pov.tmp.Ab1-yZ",
        "b_0000.pov.tmp.Ab12yZ", "a_0000.png.tmp.Ab12yZ"}) {
    EXPECT_TRUE(exists(kept)) << kept;
  }
  for (const char* removed : {"a_0002.pov", "a_0002.png", "a_00003.pov", "a_0000.pov.tmp.Ab12yZ",
                              "a_0007.pov.tmp.Ab12yZ"}) {
    EXPECT_FALSE(exists(removed)) << removed;
  }
}

TEST_F(StaleFrames, RemovesSubframesBeyondThisRunsBlur) {
  for (const char* name :
       {"a_0000.pov", "a_0000_s00.pov", "a_0000_s01.pov", "a_0000_s02.pov", "a_0001_s00.pov",
        "a_0005_s00.pov", "a_00000_s00.pov", "a_0000_s03.pov.tmp.Ab12yZ", "a_0000_s3.pov",
        "a_0000_s100.pov", "a_0000_x00.pov", "a_0000_s00.png", "a_0000_s00.txt"}) {
    touch(name);
  }
  // Two frames of two sub-frames: _s02, frame 5's and the wider name's go, and the
  // killed run's temporary.
  EXPECT_EQ(remove_stale_frames((dir_ / "a_").string(), 2, 4, 2), 4u);
  for (const char* kept :
       {"a_0000.pov", "a_0000_s00.pov", "a_0000_s01.pov", "a_0001_s00.pov", "a_0000_s3.pov",
        "a_0000_s100.pov", "a_0000_x00.pov", "a_0000_s00.png", "a_0000_s00.txt"}) {
    EXPECT_TRUE(exists(kept)) << kept;
  }
  for (const char* removed :
       {"a_0000_s02.pov", "a_0005_s00.pov", "a_00000_s00.pov", "a_0000_s03.pov.tmp.Ab12yZ"}) {
    EXPECT_FALSE(exists(removed)) << removed;
  }
  // Without blur, no sub-frame scene is this run's.
  EXPECT_EQ(remove_stale_frames((dir_ / "a_").string(), 2, 4), 3u);
  EXPECT_TRUE(exists("a_0000.pov"));
  EXPECT_FALSE(exists("a_0000_s00.pov"));
}

}  // namespace
}  // namespace keyframe
