// The write-if-changed, atomic file writers and the staged file (base/atomic_write.hpp).
#include <gtest/gtest.h>
#include <sys/stat.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>

#include "keyframe/base/atomic_write.hpp"
#include "temp_folder.hpp"

namespace keyframe {
namespace {

namespace fs = std::filesystem;

using WriteFile = test::TempFolderTest;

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

}  // namespace
}  // namespace keyframe
