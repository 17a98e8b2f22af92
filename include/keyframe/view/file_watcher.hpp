// The viewer's live reload: tells when any of a few files (the keyframes, an ease
// table, a camera path, a mesh) has been saved, however the editor saves it.
//
// Each file is watched through its directory with inotify, so that a save by
// write-and-rename (vim, emacs, VS Code), a truncate-then-write, a delete and a later
// re-create are all seen; where inotify cannot watch (no inotify, too many watches, a
// network file system that sends no events), the file is polled every
// `poll_interval`. Either way a change is reported only once the file has settled: its
// state (existence, size, modification time, inode) unchanged for `settle` seconds, so a
// half-written file is not read.
#pragma once

#include <memory>
#include <string>
#include <vector>

namespace keyframe::view {

struct WatchSettings {
  double poll_interval = 0.25;  // s: how often a polled file is looked at
  double settle = 0.05;         // s: how long a changed file must stay the same
  bool force_polling = false;   // no inotify at all (the tests, and KF_WATCH=poll)
};

class FileWatcher {
 public:
  // `now`: the steady wall clock in seconds, as every call below takes it.
  FileWatcher(const std::vector<std::string>& paths, double now,
              const WatchSettings& settings = {});
  ~FileWatcher();
  FileWatcher(const FileWatcher&) = delete;
  FileWatcher& operator=(const FileWatcher&) = delete;

  // Watches these files instead (a reload may name a different ease table); a file in
  // both lists keeps its state.
  void set_paths(const std::vector<std::string>& paths, double now);

  // Reads the pending events without blocking and looks at the polled files that are
  // due. True once some file has changed since the last true and has settled.
  bool poll(double now);

  // Blocks until something may be due (an inotify event, a settle or a poll time) or
  // `max_wait` seconds have passed, whichever is first; then call poll(). The viewer's
  // watching thread sleeps here.
  void wait(double now, double max_wait) const;

  // The files that inotify does not cover and that are polled. A file polled because
  // its directory could not be watched (not there yet, say) is tried again each time it
  // is polled, and watched by inotify from when it can be.
  std::vector<std::string> polled_paths() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace keyframe::view
