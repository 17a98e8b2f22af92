// Frame names and the write-if-changed, atomic file writer.
#include <gtest/gtest.h>
#include <sys/stat.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>

#include "keyframe/output_files.hpp"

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

TEST(FrameNames, DirectoryOfThePrefix) {
  EXPECT_EQ(prefix_directory("out/anim_"), "out");
  EXPECT_EQ(prefix_directory("anim_"), ".");
  EXPECT_EQ(prefix_directory("a/b/"), "a/b");
  EXPECT_EQ(prefix_directory("/frame"), "/");
}

class WriteFile : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() /
           ("keyframe-test-" + std::to_string(::getpid()) + "-" +
            ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }
  std::string path(const char* name) const { return (dir_ / name).string(); }
  static std::string contents(const std::string& p) {
    std::ifstream in(p, std::ios::binary);
    std::stringstream s;
    s << in.rdbuf();
    return s.str();
  }
  std::size_t files_in_dir() const {
    return static_cast<std::size_t>(
        std::distance(fs::directory_iterator(dir_), fs::directory_iterator()));
  }
  fs::path dir_;
};

TEST_F(WriteFile, WritesAndLeavesNoTemporaryBehind) {
  EXPECT_EQ(write_file_if_changed(path("a.pov"), "hello\n"), WriteResult::written);
  EXPECT_EQ(contents(path("a.pov")), "hello\n");
  EXPECT_EQ(files_in_dir(), 1u);
}

TEST_F(WriteFile, KeepsAnUnchangedFileAndItsTime) {
  write_file_if_changed(path("a.pov"), "same");
  const auto old_time = fs::last_write_time(path("a.pov")) - std::chrono::hours(1);
  fs::last_write_time(path("a.pov"), old_time);
  EXPECT_EQ(write_file_if_changed(path("a.pov"), "same"), WriteResult::unchanged);
  EXPECT_EQ(fs::last_write_time(path("a.pov")), old_time);
  EXPECT_EQ(write_file_if_changed(path("a.pov"), "different"), WriteResult::written);
  EXPECT_EQ(contents(path("a.pov")), "different");
  EXPECT_NE(fs::last_write_time(path("a.pov")), old_time);
  // Same length, different bytes.
  EXPECT_EQ(write_file_if_changed(path("a.pov"), "differenT"), WriteResult::written);
}

// A table written in blocks larger than StagedFile's buffer: in place only on commit,
// only when different, and a StagedFile dropped before commit leaves the old file.
TEST_F(WriteFile, StagedFileReplacesOnlyWholeAndChanged) {
  std::string big;
  for (int i = 0; i < 20000; ++i) big += "row " + std::to_string(i) + "\n";  // > 64 KiB
  {
    StagedFile file(path("t.csv"));
    file.append(big.substr(0, 100000));
    EXPECT_FALSE(fs::exists(path("t.csv")));  // nothing under the name before commit
    file.append(big.substr(100000));
    EXPECT_EQ(file.commit(), WriteResult::written);
  }
  EXPECT_EQ(contents(path("t.csv")), big);
  EXPECT_EQ(files_in_dir(), 1u);

  const auto old_time = fs::last_write_time(path("t.csv")) - std::chrono::hours(1);
  fs::last_write_time(path("t.csv"), old_time);
  {
    StagedFile same(path("t.csv"));
    same.append(big);
    EXPECT_EQ(same.commit(), WriteResult::unchanged);
  }
  EXPECT_EQ(fs::last_write_time(path("t.csv")), old_time);
  // Longer, the same length (one byte changed at the end), shorter: each against `big`.
  for (const std::string& other : {big + "x", big.substr(0, big.size() - 1) + "!", big.substr(1)}) {
    write_file_if_changed(path("t.csv"), big);
    StagedFile changed(path("t.csv"));
    changed.append(other);
    EXPECT_EQ(changed.commit(), WriteResult::written);
    EXPECT_EQ(contents(path("t.csv")), other);
  }
  {
    StagedFile dropped(path("t.csv"));
    dropped.append(big + big);  // a run that failed after writing some rows
  }
  EXPECT_EQ(contents(path("t.csv")), big.substr(1));
  EXPECT_EQ(files_in_dir(), 1u);
}

TEST_F(WriteFile, StagedFileMakesItsFolderAndReportsOneItCannotMake) {
  StagedFile(path("new/t.csv")).commit();
  EXPECT_EQ(contents(path("new/t.csv")), "");
  write_file_if_changed(path("plain"), "a file, not a folder");
  EXPECT_THROW(StagedFile(path("plain/t.csv")), std::runtime_error);
}

// A run killed before its commit leaves its temporary; the next StagedFile of that
// name removes it (and nothing else).
TEST_F(WriteFile, StagedFileRemovesAKilledRunsTemporary) {
  write_file_if_changed(path("t.csv.tmp.Ab3xYz"), "rows of a killed run");
  write_file_if_changed(path("t.csv.tmp.notmine"), "kept");
  write_file_if_changed(path("u.csv.tmp.Ab3xYz"), "kept");
  StagedFile file(path("t.csv"));
  file.append("new");
  file.commit();
  EXPECT_FALSE(fs::exists(path("t.csv.tmp.Ab3xYz")));
  EXPECT_TRUE(fs::exists(path("t.csv.tmp.notmine")));
  EXPECT_TRUE(fs::exists(path("u.csv.tmp.Ab3xYz")));
  EXPECT_EQ(files_in_dir(), 3u);
}

TEST_F(WriteFile, GivesNewFilesTheUsualMode) {
  const mode_t old_mask = ::umask(022);
  write_file_if_changed(path("a.pov"), "x");
  ::umask(old_mask);
  struct stat info;
  ASSERT_EQ(::stat(path("a.pov").c_str(), &info), 0);
  EXPECT_EQ(info.st_mode & 0777, 0644u);
}

TEST_F(WriteFile, ReportsAnUnwritableDirectory) {
  EXPECT_THROW(write_file_if_changed(path("missing/a.pov"), "x"), std::runtime_error);
}

TEST_F(WriteFile, LongerAndShorterFilesAreNotUnchanged) {
  write_file_if_changed(path("a.pov"), "same");
  EXPECT_EQ(write_file_if_changed(path("a.pov"), "sam"), WriteResult::written);
  EXPECT_EQ(write_file_if_changed(path("a.pov"), "same"), WriteResult::written);
  EXPECT_EQ(write_file_if_changed(path("a.pov"), ""), WriteResult::written);
  EXPECT_EQ(write_file_if_changed(path("a.pov"), ""), WriteResult::unchanged);
}

TEST_F(WriteFile, FrameWriterWritesNewKeepsUnchangedAndReplacesChanged) {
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

TEST_F(WriteFile, FrameWriterWritesSubframesAsItWritesFrames) {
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
TEST_F(WriteFile, FrameWriterRemovesTheScenesItCreated) {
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

TEST_F(WriteFile, CreatedPathsRemovesWhatTheRunMadeAndNothingElse) {
  write_file_if_changed(path("old.txt"), "old");
  CreatedPaths created;
  created.create_directories(path("new/deeper"));
  created.create_directories(path("new/other"));
  created.note_if_new(path("old.txt"));
  created.note_if_new(path("new/deeper/made.txt"));
  write_file_if_changed(path("new/deeper/made.txt"), "made");
  write_file_if_changed(path("old.txt"), "replaced");
  fs::create_directories(dir_ / "new" / "other" / "theirs");  // not this run's: kept, and its parents
  created.remove();
  EXPECT_EQ(contents(path("old.txt")), "replaced");
  EXPECT_FALSE(fs::exists(path("new/deeper")));
  EXPECT_TRUE(fs::exists(path("new/other/theirs")));
}

TEST_F(WriteFile, FrameWriterReportsAMissingDirectory) {
  EXPECT_THROW(FrameWriter(path("missing/f_"), 2, 4), std::runtime_error);
}

TEST_F(WriteFile, ReadInputRefusesADirectory) {
  try {
    read_input(dir_.string());
    FAIL() << "no exception";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("is a directory"), std::string::npos);
  }
  EXPECT_THROW(read_input(path("does-not-exist")), std::runtime_error);
}

}  // namespace
}  // namespace keyframe

namespace keyframe {
namespace {

class StaleFrames : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ =
        std::filesystem::temp_directory_path() / ("keyframe-stale-" + std::to_string(::getpid()));
    std::filesystem::remove_all(dir_);
    std::filesystem::create_directories(dir_);
  }
  void TearDown() override { std::filesystem::remove_all(dir_); }
  void touch(const std::string& name) { std::ofstream(dir_ / name) << "x"; }
  bool exists(const std::string& name) { return std::filesystem::exists(dir_ / name); }
  std::filesystem::path dir_;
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
