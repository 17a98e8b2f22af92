// Watching through the directory, not the file: an inotify watch on a file follows its
// inode, so after a write-and-rename save it would be watching the old, unlinked file.
// A watch on the directory sees every name in it come and go; the events are filtered
// to the names watched.
//
// Each file keeps the state it had when last reported (or when it was first watched)
// and the state it had when last looked at. An event, or a look that finds the state
// different, starts the settle time again; a look at the end of the settle time that
// finds the state as it was reports the file. Nothing is read here: the viewer reloads
// the files when poll() says so.
#include "keyframe/view/file_watcher.hpp"

#include <poll.h>
#include <sys/inotify.h>
#include <sys/stat.h>
#include <sys/statfs.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <ctime>
#include <filesystem>
#include <limits>

namespace keyframe::view {
namespace {

// What a save changes. Not ctime: a chmod or a hard link changes it, and the contents
// are the same. The device goes with the inode: inode numbers are per file system.
struct FileState {
  bool exists = false;
  off_t size = 0;
  std::time_t mtime_s = 0;
  long mtime_ns = 0;
  dev_t device = 0;
  ino_t inode = 0;

  bool operator==(const FileState& o) const {
    return exists == o.exists && size == o.size && mtime_s == o.mtime_s && mtime_ns == o.mtime_ns &&
           device == o.device && inode == o.inode;
  }
  bool operator!=(const FileState& o) const { return !(*this == o); }
};

FileState state_of(const std::string& path) {
  struct stat st {};
  if (::stat(path.c_str(), &st) != 0) return {};
  return {true, st.st_size, st.st_mtim.tv_sec, st.st_mtim.tv_nsec, st.st_dev, st.st_ino};
}

// File systems where inotify sees only the changes made on this machine (the editor
// may be on another: the server of an NFS or SMB share, the host of a VM's shared
// folder, the far side of sshfs), so a file there is polled. From linux/magic.h and
// the file systems' sources.
bool events_are_local_only(const std::string& dir) {
  struct statfs fs {};
  if (::statfs(dir.c_str(), &fs) != 0) return false;
  switch (static_cast<std::uint32_t>(fs.f_type)) {
    case 0x6969:      // NFS
    case 0x517B:      // SMB
    case 0xFF534D42:  // CIFS
    case 0xFE534D42:  // SMB2
    case 0x01021997:  // 9P (WSL2's Windows drives, QEMU shares)
    case 0x65735546:  // FUSE (sshfs, virtiofs)
    case 0x6B414653:  // AFS
    case 0x00C36400:  // Ceph
    case 0x786F4256:  // VirtualBox shared folders
      return true;
    default:
      return false;
  }
}

constexpr std::uint32_t kDirectoryEvents = IN_CLOSE_WRITE | IN_MOVED_TO | IN_MOVED_FROM |
                                           IN_CREATE | IN_DELETE | IN_MODIFY | IN_ATTRIB |
                                           IN_DELETE_SELF | IN_MOVE_SELF | IN_ONLYDIR;
// The directory itself gone, moved (the watch follows it, the path no longer leads to
// it) or unmounted: its files are polled until the path leads to a directory again.
constexpr std::uint32_t kWatchLost = IN_IGNORED | IN_DELETE_SELF | IN_MOVE_SELF | IN_UNMOUNT;

struct Watched {
  std::string path;      // as given, for polled_paths()
  std::string absolute;  // made absolute when given: a later chdir does not move it
  std::string dir;
  std::string name;
  int wd = -1;  // the directory's inotify watch; -1: polled
  FileState reported;
  FileState seen;
  bool pending = false;      // changed since reported, not settled yet
  bool saved = false;        // an event that only a write, a rename or a delete sends
  bool fresh_event = false;  // an event since the last look
  double last_change = 0;    // s: the last event or change of state seen
  double next_poll = 0;      // s: when a polled file is looked at next
};

}  // namespace

struct FileWatcher::Impl {
  WatchSettings settings;
  bool polling_only = false;
  int fd = -1;
  std::vector<Watched> files;
  std::vector<int> watches;  // every watch added and not yet removed

  explicit Impl(const WatchSettings& s) : settings(s) {
    const char* env = std::getenv("KF_WATCH");
    polling_only = settings.force_polling || (env && std::strcmp(env, "poll") == 0);
    // Without inotify (an old kernel, a seccomp profile, fs.inotify.max_user_instances
    // reached) every file is polled.
    if (!polling_only) fd = ::inotify_init1(IN_NONBLOCK | IN_CLOEXEC);
  }
  ~Impl() {
    if (fd >= 0) ::close(fd);  // removes every watch
  }

  // True when the file's directory is watched now. A symbolic link is polled: a save
  // changes the file it leads to, in that file's directory, which is not watched.
  bool try_watch(Watched& f) {
    if (fd < 0 || f.name.empty()) return false;
    struct stat st {};
    if (::lstat(f.absolute.c_str(), &st) == 0 && S_ISLNK(st.st_mode)) return false;
    if (events_are_local_only(f.dir)) return false;
    // ENOENT (no such directory yet), ENOSPC (fs.inotify.max_user_watches), EACCES:
    // polled, and tried again at each poll.
    const int wd = ::inotify_add_watch(fd, f.dir.c_str(), kDirectoryEvents);
    if (wd < 0) return false;
    // A second file in the same directory gets the same watch back.
    if (std::find(watches.begin(), watches.end(), wd) == watches.end()) watches.push_back(wd);
    f.wd = wd;
    return true;
  }

  void remove_unused_watches() {
    for (auto it = watches.begin(); it != watches.end();) {
      const int wd = *it;
      if (std::none_of(files.begin(), files.end(), [wd](const Watched& f) { return f.wd == wd; })) {
        ::inotify_rm_watch(fd, wd);
        it = watches.erase(it);
      } else {
        ++it;
      }
    }
  }

  static void touch(Watched& f, double now, bool saved) {
    f.pending = true;
    f.fresh_event = true;
    f.last_change = now;
    f.saved = f.saved || saved;
  }

  void set_paths(const std::vector<std::string>& paths, double now) {
    std::vector<Watched> next;
    for (const std::string& p : paths) {
      std::error_code ec;
      std::filesystem::path abs = std::filesystem::absolute(p, ec);
      if (ec) abs = p;
      abs = abs.lexically_normal();
      const std::string key = abs.string();
      if (std::any_of(next.begin(), next.end(),
                      [&](const Watched& w) { return w.absolute == key; })) {
        continue;
      }
      auto kept = std::find_if(files.begin(), files.end(),
                               [&](const Watched& w) { return w.absolute == key; });
      if (kept != files.end()) {
        next.push_back(std::move(*kept));
        next.back().path = p;
        continue;
      }
      Watched w;
      w.path = p;
      w.absolute = key;
      w.dir = abs.parent_path().string();
      w.name = abs.filename().string();
      // The watch before the first look, so that a save in between is not missed.
      if (!polling_only) try_watch(w);
      w.reported = w.seen = state_of(w.absolute);
      w.last_change = now;
      w.next_poll = now + settings.poll_interval;
      next.push_back(std::move(w));
    }
    files = std::move(next);
    remove_unused_watches();
  }

  void watch_lost(int wd, double now) {
    watches.erase(std::remove(watches.begin(), watches.end(), wd), watches.end());
    // Already gone after IN_IGNORED (EINVAL then); needed after IN_MOVE_SELF.
    ::inotify_rm_watch(fd, wd);
    for (Watched& f : files) {
      if (f.wd != wd) continue;
      f.wd = -1;
      f.next_poll = now;
      touch(f, now, false);
    }
  }

  void read_events(double now) {
    if (fd < 0) return;
    alignas(struct inotify_event) char buffer[16384];
    for (;;) {
      const ssize_t n = ::read(fd, buffer, sizeof buffer);
      if (n < 0 && errno == EINTR) continue;
      if (n <= 0) return;  // EAGAIN: no more events
      for (ssize_t at = 0; at < n;) {
        inotify_event event;
        std::memcpy(&event, buffer + at, sizeof event);
        const char* name = buffer + at + sizeof event;
        at += static_cast<ssize_t>(sizeof event + event.len);
        if (event.mask & IN_Q_OVERFLOW) {
          // Events were dropped: any watched file may have changed.
          for (Watched& f : files) {
            if (f.wd >= 0) touch(f, now, true);
          }
          continue;
        }
        if (event.mask & kWatchLost) {
          watch_lost(event.wd, now);
          continue;
        }
        if (event.len == 0) continue;
        // IN_ATTRIB alone is a touch or a chmod: the look at the state decides.
        const bool saved = (event.mask & ~static_cast<std::uint32_t>(IN_ATTRIB)) != 0;
        for (Watched& f : files) {
          if (f.wd == event.wd && f.name == name) touch(f, now, saved);
        }
      }
    }
  }

  bool poll(double now) {
    read_events(now);
    bool changed = false;
    for (Watched& f : files) {
      bool look = f.fresh_event;
      if (f.wd < 0 && now >= f.next_poll) {
        look = true;
        f.next_poll = now + settings.poll_interval;
        // A directory made since, or a watch freed: back to inotify (and the look below
        // is after the watch, so that nothing falls between the two).
        if (!polling_only) try_watch(f);
      }
      const bool settled_by_now = f.pending && now >= f.last_change + settings.settle;
      if (!look && !settled_by_now) continue;
      f.fresh_event = false;
      const FileState state = state_of(f.absolute);
      if (state != f.seen) {
        f.seen = state;
        f.pending = true;
        f.last_change = now;
        continue;
      }
      if (!settled_by_now) continue;
      // An event that only a save sends is a change even when the state looks the same
      // (a save of the same size within the file system's timestamp granularity); a
      // state back to the one reported, with no such event, is not.
      if (f.saved || state != f.reported) changed = true;
      f.reported = state;
      f.pending = false;
      f.saved = false;
    }
    return changed;
  }

  void wait(double now, double max_wait) const {
    double timeout = max_wait;
    for (const Watched& f : files) {
      if (f.pending) timeout = std::min(timeout, f.last_change + settings.settle - now);
      if (f.wd < 0) timeout = std::min(timeout, f.next_poll - now);
    }
    if (!(timeout > 0)) return;
    // Rounded up: woken a little before a deadline, the caller would poll too early
    // and come straight back here with a timeout of 0.
    const double ms = std::min(std::ceil(timeout * 1000), double{std::numeric_limits<int>::max()});
    if (fd >= 0) {
      pollfd p{fd, POLLIN, 0};
      // EINTR returns early: the caller polls and waits again.
      ::poll(&p, 1, static_cast<int>(ms));
    } else {
      const double s = std::floor(ms / 1000);
      const timespec t{static_cast<std::time_t>(s), static_cast<long>((ms - s * 1000) * 1e6)};
      ::nanosleep(&t, nullptr);
    }
  }
};

FileWatcher::FileWatcher(const std::vector<std::string>& paths, double now,
                         const WatchSettings& settings)
    : impl_(std::make_unique<Impl>(settings)) {
  impl_->set_paths(paths, now);
}

FileWatcher::~FileWatcher() = default;

void FileWatcher::set_paths(const std::vector<std::string>& paths, double now) {
  impl_->set_paths(paths, now);
}

bool FileWatcher::poll(double now) { return impl_->poll(now); }

void FileWatcher::wait(double now, double max_wait) const { impl_->wait(now, max_wait); }

std::vector<std::string> FileWatcher::polled_paths() const {
  std::vector<std::string> polled;
  for (const Watched& f : impl_->files) {
    if (f.wd < 0) polled.push_back(f.path);
  }
  return polled;
}

}  // namespace keyframe::view
