// The live reload's watcher, through inotify and through polling alike: every way an
// editor saves, a file changing while it is written, deleted, in a directory that is not
// there yet, and the list of files changed.
//
// Time is given explicitly: poll() is called every kStep of made-up time, so that the
// settle time is counted in those steps and not in real time, and the tests neither
// sleep nor depend on how fast they run. The file system is real; each edit changes the
// size, or sets the modification time explicitly, so that no test depends on the
// timestamps' granularity. Only the tests of wait() take real time (a few hundredths
// of a second each).
#include <fcntl.h>
#include <gtest/gtest.h>
#include <sys/stat.h>
#include <unistd.h>

#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <optional>
#include <string>
#include <thread>
#include <vector>

#include "keyframe/view/file_watcher.hpp"
#include "temp_folder.hpp"

namespace keyframe::view {
namespace {

namespace fs = std::filesystem;

struct Mode {
  const char* name;
  bool polling;
};
constexpr Mode kModes[] = {{"inotify", false}, {"polling", true}};

constexpr double kSettle = 0.05;  // s
// s between two polls, and the poll interval: a polled file is looked at in every poll.
constexpr double kStep = 0.01;
// s: long enough for any change to settle and be seen, in either mode.
constexpr double kLong = 0.3;

WatchSettings settings_for(const Mode& mode, double poll_interval = kStep) {
  WatchSettings s;
  s.poll_interval = poll_interval;
  s.settle = kSettle;
  s.force_polling = mode.polling;
  return s;
}

void write_file(const std::string& p, const std::string& text) {
  std::ofstream out(p, std::ios::binary | std::ios::trunc);
  out << text;
}

void append(const std::string& p, const std::string& text) {
  std::ofstream out(p, std::ios::binary | std::ios::app);
  out << text;
}

// Over the file's first bytes, keeping its inode and whatever follows.
void overwrite_in_place(const std::string& p, const std::string& text) {
  std::fstream out(p, std::ios::binary | std::ios::in | std::ios::out);
  out.seekp(0);
  out << text;
}

void set_mtime(const std::string& p, long seconds, long nanoseconds) {
  const timespec times[2] = {{seconds, nanoseconds}, {seconds, nanoseconds}};
  ASSERT_EQ(::utimensat(AT_FDCWD, p.c_str(), times, 0), 0);
}

// Polls every kStep for `duration` from `now` (moved on); the times poll() said true.
std::vector<double> poll_for(FileWatcher& watcher, double& now, double duration) {
  std::vector<double> reports;
  const double end = now + duration - kStep / 2;
  while (now < end) {
    now += kStep;
    if (watcher.poll(now)) reports.push_back(now);
  }
  return reports;
}

// The inotify watches the process holds, from /proc/self/fdinfo (nullopt without
// /proc): a watcher that kept the watches of files no longer listed would use up
// fs.inotify.max_user_watches over a long session.
std::optional<std::size_t> inotify_watches() {
  std::error_code ec;
  fs::directory_iterator fds("/proc/self/fd", ec);
  if (ec) return std::nullopt;
  std::size_t count = 0;
  for (const fs::directory_entry& fd : fds) {
    if (fs::read_symlink(fd.path(), ec).string() != "anon_inode:inotify") continue;
    std::ifstream info("/proc/self/fdinfo/" + fd.path().filename().string());
    for (std::string line; std::getline(info, line);) {
      if (line.rfind("inotify wd:", 0) == 0) ++count;
    }
  }
  return count;
}

double seconds_since(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

class FileWatching : public test::TempFolderTest {
 protected:
  void SetUp() override {
    TempFolderTest::SetUp();
    // KF_WATCH=poll in the environment would make every watcher poll.
    if (const char* env = std::getenv("KF_WATCH")) saved_env_ = env;
    ::unsetenv("KF_WATCH");
  }
  void TearDown() override {
    if (saved_env_) ::setenv("KF_WATCH", saved_env_->c_str(), 1);
    TempFolderTest::TearDown();
  }

  // A folder for one mode's run of the test.
  std::string folder(const Mode& mode) const {
    const fs::path d = dir_ / mode.name;
    fs::create_directories(d);
    return d.string();
  }

  // With inotify, `directories` watches (one a directory, however many files in it).
  static void expect_watched_as(const Mode& mode, const FileWatcher& watcher,
                                const std::vector<std::string>& paths,
                                std::size_t directories = 1) {
    if (mode.polling) {
      EXPECT_EQ(watcher.polled_paths(), paths);
      directories = 0;
    } else {
      EXPECT_TRUE(watcher.polled_paths().empty());
    }
    if (const std::optional<std::size_t> watches = inotify_watches()) {
      EXPECT_EQ(*watches, directories);
    }
  }

  std::optional<std::string> saved_env_;
};

TEST_F(FileWatching, AnInPlaceWriteIsReportedOnceAfterItSettles) {
  for (const Mode& mode : kModes) {
    SCOPED_TRACE(mode.name);
    const std::string a = folder(mode) + "/a.key";
    write_file(a, "0 0 0 0\n");
    double now = 100;
    FileWatcher watcher({a}, now, settings_for(mode));
    expect_watched_as(mode, watcher, {a});
    EXPECT_TRUE(poll_for(watcher, now, kLong).empty());

    overwrite_in_place(a, "0 0 0 0 and more\n");
    const double written = now;
    const std::vector<double> reports = poll_for(watcher, now, kLong);
    ASSERT_EQ(reports.size(), 1u);
    EXPECT_GE(reports[0], written + kSettle);

    // The next write is a change from the state reported.
    overwrite_in_place(a, "1 1 1 1 and more, and more\n");
    EXPECT_EQ(poll_for(watcher, now, kLong).size(), 1u);
  }
}

TEST_F(FileWatching, SavesByRenameAreReported) {
  for (const Mode& mode : kModes) {
    SCOPED_TRACE(mode.name);
    const std::string d = folder(mode);
    const std::string a = d + "/a.key";
    write_file(a, "0 0 0 0\n");
    double now = 0;
    FileWatcher watcher({a}, now, settings_for(mode));

    // VS Code, emacs, most atomic writers: a temporary file renamed over the file.
    write_file(d + "/.a.key.tmp123", "0 0 0 0\n1 1 1 1\n");
    EXPECT_TRUE(poll_for(watcher, now, kLong).empty());  // another name
    fs::rename(d + "/.a.key.tmp123", a);
    EXPECT_EQ(poll_for(watcher, now, kLong).size(), 1u);

    // vim (backupcopy=no): the file renamed to its backup, a new file written, the backup
    // removed.
    fs::rename(a, a + "~");
    write_file(a, "0 0 0 0\n1 1 1 1\n2 2 2 2\n");
    fs::remove(a + "~");
    EXPECT_EQ(poll_for(watcher, now, kLong).size(), 1u);

    // Another file of the same size and modification time renamed over it: only the
    // inode tells (or the event).
    write_file(d + "/.a.key.tmp456", "9 9 9 9\n9 9 9 9\n9 9 9 9\n");
    set_mtime(a, 1700000000, 0);
    set_mtime(d + "/.a.key.tmp456", 1700000000, 0);
    EXPECT_EQ(poll_for(watcher, now, kLong).size(), 1u);  // the mtime set on a
    fs::rename(d + "/.a.key.tmp456", a);
    EXPECT_EQ(poll_for(watcher, now, kLong).size(), 1u);
    expect_watched_as(mode, watcher, {a});
  }
}

TEST_F(FileWatching, ThroughInotifyASaveIsSeenEvenIfTheStateLooksTheSame) {
  // Two saves of the same size within the file system's timestamp granularity look
  // the same to stat; made so here by putting the modification time back. Polling
  // cannot tell them apart, inotify's events can.
  const Mode inotify = kModes[0];
  const std::string a = folder(inotify) + "/a.key";
  write_file(a, "0 0 0 0\n");
  set_mtime(a, 1700000000, 0);
  double now = 0;
  FileWatcher watcher({a}, now, settings_for(inotify));
  overwrite_in_place(a, "1 1 1 1\n");
  set_mtime(a, 1700000000, 0);
  EXPECT_EQ(poll_for(watcher, now, kLong).size(), 1u);
}

TEST_F(FileWatching, ATruncateThenAWriteIsOneChange) {
  for (const Mode& mode : kModes) {
    SCOPED_TRACE(mode.name);
    const std::string a = folder(mode) + "/a.key";
    write_file(a, "0 0 0 0\n");
    double now = 0;
    FileWatcher watcher({a}, now, settings_for(mode));

    fs::resize_file(a, 0);
    EXPECT_TRUE(poll_for(watcher, now, 2 * kStep).empty());  // empty, within the settle time
    append(a, "0 0 0 0\n1 1 1 1\n");
    const std::vector<double> reports = poll_for(watcher, now, kLong);
    ASSERT_EQ(reports.size(), 1u);
  }
}

TEST_F(FileWatching, ADeleteAndALaterRecreateAreTwoChanges) {
  for (const Mode& mode : kModes) {
    SCOPED_TRACE(mode.name);
    const std::string a = folder(mode) + "/a.key";
    write_file(a, "0 0 0 0\n");
    double now = 0;
    FileWatcher watcher({a}, now, settings_for(mode));

    fs::remove(a);
    EXPECT_EQ(poll_for(watcher, now, kLong).size(), 1u);  // the viewer says it is gone
    EXPECT_TRUE(poll_for(watcher, now, kLong).empty());
    write_file(a, "0 0 0 0\n1 1 1 1\n");
    EXPECT_EQ(poll_for(watcher, now, kLong).size(), 1u);
    expect_watched_as(mode, watcher, {a});
  }
}

TEST_F(FileWatching, AFileStillBeingWrittenIsReportedOnlyOnceItSettles) {
  for (const Mode& mode : kModes) {
    SCOPED_TRACE(mode.name);
    const std::string a = folder(mode) + "/a.key";
    write_file(a, "0 0 0 0\n");
    double now = 0;
    FileWatcher watcher({a}, now, settings_for(mode));

    // Written a part at a time, each sooner after the last than the settle time.
    append(a, "1 1");
    for (int line = 2; line < 6; ++line) {
      EXPECT_TRUE(poll_for(watcher, now, 3 * kStep).empty()) << "after part " << line;
      append(a, " 1 1\n" + std::to_string(line) + " " + std::to_string(line));
    }
    append(a, " 9 9\n");
    const double finished = now;
    const std::vector<double> reports = poll_for(watcher, now, kLong);
    ASSERT_EQ(reports.size(), 1u);
    EXPECT_GE(reports[0], finished + kSettle);
  }
}

TEST_F(FileWatching, ChangesOfTheModificationTimeAloneCountToTheNanosecond) {
  for (const Mode& mode : kModes) {
    SCOPED_TRACE(mode.name);
    const std::string a = folder(mode) + "/a.key";
    write_file(a, "0 0 0 0\n");
    set_mtime(a, 1700000000, 500);
    double now = 0;
    FileWatcher watcher({a}, now, settings_for(mode));

    set_mtime(a, 1700000000, 501);  // `touch`, a save of the same size
    EXPECT_EQ(poll_for(watcher, now, kLong).size(), 1u);
    // A chmod is not a save: the contents are the same.
    fs::permissions(a, fs::perms::owner_read | fs::perms::owner_write);
    EXPECT_TRUE(poll_for(watcher, now, kLong).empty());
  }
}

TEST_F(FileWatching, AFileInADirectoryNotThereYetIsPolledUntilItIs) {
  for (const Mode& mode : kModes) {
    SCOPED_TRACE(mode.name);
    const std::string later = folder(mode) + "/later";
    const std::string a = later + "/a.key";
    double now = 0;
    FileWatcher watcher({a}, now, settings_for(mode));
    EXPECT_EQ(watcher.polled_paths(), std::vector<std::string>{a});
    EXPECT_TRUE(poll_for(watcher, now, kLong).empty());

    fs::create_directory(later);
    write_file(a, "0 0 0 0\n");
    EXPECT_EQ(poll_for(watcher, now, kLong).size(), 1u);
    // With inotify, the directory is watched once it is there.
    expect_watched_as(mode, watcher, {a});
    write_file(a, "0 0 0 0\n1 1 1 1\n");
    EXPECT_EQ(poll_for(watcher, now, kLong).size(), 1u);
  }
}

TEST_F(FileWatching, ADirectoryRemovedAndMadeAgainIsWatchedAgain) {
  for (const Mode& mode : kModes) {
    SCOPED_TRACE(mode.name);
    const std::string d = folder(mode) + "/keys";
    const std::string a = d + "/a.key";
    fs::create_directory(d);
    write_file(a, "0 0 0 0\n");
    double now = 0;
    FileWatcher watcher({a}, now, settings_for(mode));

    fs::remove_all(d);
    EXPECT_EQ(poll_for(watcher, now, kLong).size(), 1u);
    EXPECT_EQ(watcher.polled_paths(), std::vector<std::string>{a});  // its watch has gone
    fs::create_directory(d);
    write_file(a, "0 0 0 0\n1 1 1 1\n");
    EXPECT_EQ(poll_for(watcher, now, kLong).size(), 1u);
    expect_watched_as(mode, watcher, {a});
    write_file(a, "0 0 0 0\n");
    EXPECT_EQ(poll_for(watcher, now, kLong).size(), 1u);
  }
}

TEST_F(FileWatching, ForcedPollingPollsEveryFile) {
  const Mode polling = kModes[1];
  const std::string a = folder(polling) + "/a.key", b = folder(polling) + "/b.ease";
  write_file(a, "0 0 0 0\n");
  write_file(b, "0 0\n");
  double now = 0;
  FileWatcher watcher({a, b}, now, settings_for(polling));
  EXPECT_EQ(watcher.polled_paths(), (std::vector<std::string>{a, b}));
  write_file(b, "0 0\n1 1\n");
  EXPECT_EQ(poll_for(watcher, now, kLong).size(), 1u);

  // KF_WATCH=poll does the same for a watcher that would use inotify.
  ::setenv("KF_WATCH", "poll", 1);
  FileWatcher from_env({a, b}, now, settings_for(kModes[0]));
  ::unsetenv("KF_WATCH");
  EXPECT_EQ(from_env.polled_paths(), (std::vector<std::string>{a, b}));
  write_file(a, "0 0 0 0\n1 1 1 1\n");
  EXPECT_EQ(poll_for(from_env, now, kLong).size(), 1u);
}

TEST_F(FileWatching, AReloadMayWatchOtherFilesAndKeepsTheStateOfTheSame) {
  for (const Mode& mode : kModes) {
    SCOPED_TRACE(mode.name);
    const std::string d = folder(mode);
    fs::create_directories(d + "/sub");
    const std::string a = d + "/a.key", b = d + "/sub/b.ease", c = d + "/c.ease";
    write_file(a, "0 0 0 0\n");
    write_file(b, "0 0\n");
    double now = 0;
    FileWatcher watcher({a}, now, settings_for(mode));

    // A change to a seen but not settled when the list changes is still reported.
    write_file(a, "0 0 0 0\n1 1 1 1\n");
    EXPECT_TRUE(poll_for(watcher, now, 2 * kStep).empty());
    watcher.set_paths({b, a}, now);
    expect_watched_as(mode, watcher, {b, a}, 2);
    EXPECT_EQ(poll_for(watcher, now, kLong).size(), 1u);
    write_file(b, "0 0\n1 1\n");
    EXPECT_EQ(poll_for(watcher, now, kLong).size(), 1u);

    // A file no longer listed is no longer watched (nor is its directory, with inotify).
    watcher.set_paths({b}, now);
    expect_watched_as(mode, watcher, {b});
    write_file(a, "0 0 0 0\n");
    EXPECT_TRUE(poll_for(watcher, now, kLong).empty());
    write_file(b, "0 0\n");
    EXPECT_EQ(poll_for(watcher, now, kLong).size(), 1u);

    // A new file that is not there yet: its creation is a change.
    watcher.set_paths({c}, now);
    write_file(b, "0 0\n1 1\n2 2\n");
    EXPECT_TRUE(poll_for(watcher, now, kLong).empty());
    write_file(c, "0 0\n");
    EXPECT_EQ(poll_for(watcher, now, kLong).size(), 1u);
    expect_watched_as(mode, watcher, {c});
  }
}

TEST_F(FileWatching, ARelativePathStaysWhereItWasWhenGiven) {
  for (const Mode& mode : kModes) {
    SCOPED_TRACE(mode.name);
    const std::string d = folder(mode);
    write_file(d + "/rel.key", "0 0 0 0\n");
    const fs::path cwd = fs::current_path();
    double now = 0;
    std::optional<FileWatcher> watcher;
    fs::current_path(d);
    watcher.emplace(std::vector<std::string>{"rel.key"}, now, settings_for(mode));
    fs::current_path(cwd);
    expect_watched_as(mode, *watcher, {"rel.key"});
    write_file(d + "/rel.key", "0 0 0 0\n1 1 1 1\n");
    EXPECT_EQ(poll_for(*watcher, now, kLong).size(), 1u);
  }
}

// wait() in real time: each test bounds it on one side only, by a margin no load makes
// up (a wait cut short would come back at once; one that missed its deadline would
// sleep the whole 30 s).
constexpr double kLongWait = 30;  // s

TEST_F(FileWatching, WaitWakesForAnInotifyEvent) {
  const Mode inotify = kModes[0];
  const std::string a = folder(inotify) + "/a.key";
  write_file(a, "0 0 0 0\n");
  FileWatcher watcher({a}, 0, settings_for(inotify));
  const auto start = std::chrono::steady_clock::now();
  std::thread editor([&] {
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
    write_file(a, "0 0 0 0\n1 1 1 1\n");
  });
  watcher.wait(0, kLongWait);
  editor.join();
  EXPECT_LT(seconds_since(start), kLongWait / 2);
}

TEST_F(FileWatching, WaitWakesAtTheSettleDeadline) {
  for (const Mode& mode : kModes) {
    SCOPED_TRACE(mode.name);
    const std::string a = folder(mode) + "/a.key";
    write_file(a, "0 0 0 0\n");
    // Polled files are looked at every 100 s: the settle deadline comes first.
    double now = 0;
    FileWatcher watcher({a}, now, settings_for(mode, 100));
    write_file(a, "0 0 0 0\n1 1 1 1\n");
    now = 100;
    EXPECT_FALSE(watcher.poll(now));  // seen: settled at 100.05
    const auto start = std::chrono::steady_clock::now();
    watcher.wait(now, kLongWait);
    EXPECT_LT(seconds_since(start), kLongWait / 2);
  }
}

TEST_F(FileWatching, WaitWakesWhenAPolledFileIsDue) {
  const Mode polling = kModes[1];
  const std::string a = folder(polling) + "/a.key";
  FileWatcher watcher({a}, 0, settings_for(polling, 0.02));
  const auto start = std::chrono::steady_clock::now();
  watcher.wait(0, kLongWait);
  EXPECT_LT(seconds_since(start), kLongWait / 2);
}

TEST_F(FileWatching, WaitSleepsForMaxWaitWhenNothingIsDue) {
  for (const Mode& mode : kModes) {
    SCOPED_TRACE(mode.name);
    const std::string a = folder(mode) + "/a.key";
    write_file(a, "0 0 0 0\n");
    FileWatcher watcher({a}, 0, settings_for(mode, 100));
    auto start = std::chrono::steady_clock::now();
    watcher.wait(0, 0.03);
    EXPECT_GE(seconds_since(start), 0.029);

    // Nor once a change has been reported: nothing is left to settle.
    write_file(a, "0 0 0 0\n1 1 1 1\n");
    EXPECT_FALSE(watcher.poll(100));
    EXPECT_TRUE(watcher.poll(100.1));
    start = std::chrono::steady_clock::now();
    watcher.wait(100.1, 0.03);
    EXPECT_GE(seconds_since(start), 0.029);
  }
}

}  // namespace
}  // namespace keyframe::view
