// Writing files without ever leaving a half-written one.
#include "keyframe/base/atomic_write.hpp"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cctype>
#include <cerrno>
#include <cstring>
#include <ctime>
#include <filesystem>
#include <stdexcept>
#include <vector>

#include "keyframe/base/file_paths.hpp"

namespace keyframe {

namespace {

bool write_all(int fd, std::string_view data) {
  while (!data.empty()) {
    const ssize_t n = ::write(fd, data.data(), data.size());
    if (n < 0) {
      if (errno == EINTR) continue;
      return false;
    }
    data.remove_prefix(static_cast<std::size_t>(n));
  }
  return true;
}

}  // namespace

// True when `name` in `directory_fd` holds exactly `content`. One read of one byte
// more than `content`: a read from a regular file returns less than asked only at its
// end (keyframe handles no signals, so no read is interrupted), so a file that is
// longer, shorter or different shows in that one call, with no fstat.
// O_NONBLOCK: a FIFO of that name must not hang the run (it reads as different).
bool holds_exactly(int directory_fd, const char* name, std::string_view content,
                   std::string& scratch) {
  // O_NOATIME where allowed (our own files): comparing should not dirty every inode.
  static int no_atime = O_NOATIME;
  int fd = ::openat(directory_fd, name, O_RDONLY | O_CLOEXEC | O_NONBLOCK | no_atime);
  if (fd < 0 && errno == EPERM && no_atime != 0) {
    no_atime = 0;
    fd = ::openat(directory_fd, name, O_RDONLY | O_CLOEXEC | O_NONBLOCK);
  }
  if (fd < 0) return false;
  scratch.resize(content.size() + 1);
  ssize_t n;
  do {
    n = ::read(fd, scratch.data(), scratch.size());
  } while (n < 0 && errno == EINTR);
  ::close(fd);
  return n == static_cast<ssize_t>(content.size()) &&
         std::memcmp(scratch.data(), content.data(), content.size()) == 0;
}

namespace {

// The XXXXXX of a temporary name: random enough that two runs never collide twice.
std::string temporary_suffix() {
  static std::uint64_t state = static_cast<std::uint64_t>(::getpid()) * 0x9E3779B97F4A7C15ull ^
                               static_cast<std::uint64_t>(::time(nullptr));
  static const char kChars[] = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789";
  state = state * 6364136223846793005ull + 1442695040888963407ull;  // an LCG step
  std::uint64_t bits = state >> 16;
  std::string suffix(kTemporarySuffix, 'X');
  for (char& c : suffix) {
    c = kChars[bits % 62];
    bits /= 62;
  }
  return suffix;
}

// Creates a new temporary file beside `name` (mode 0666 less the umask, as any new
// file) and returns its descriptor, its name in `temporary`.
int create_temporary(int directory_fd, const std::string& name, std::string& temporary,
                     const std::string& shown) {
  int fd = -1;
  for (int attempt = 0; attempt < 100 && fd < 0; ++attempt) {
    // remove_stale_frames() knows this name: a run killed here leaves it for the next.
    temporary = name + std::string(kTemporaryMark) + temporary_suffix();
    fd = ::openat(directory_fd, temporary.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, 0666);
    if (fd < 0 && errno != EEXIST) break;
  }
  if (fd < 0) throw system_error("cannot create a file beside", shown);
  return fd;
}

// Closes the temporary holding all it should (`ok`) and renames it over `name`; on any
// failure removes it and throws. close() can report a failed write (a full disk on
// some filesystems).
void close_and_replace(int directory_fd, int fd, bool ok, const std::string& temporary,
                       const std::string& name, const std::string& shown) {
  int saved = errno;
  const bool closed = ::close(fd) == 0;
  if (ok && !closed) saved = errno;
  if (!ok || !closed) {
    ::unlinkat(directory_fd, temporary.c_str(), 0);
    errno = saved;
    throw system_error("cannot write", shown);
  }
  if (::renameat(directory_fd, temporary.c_str(), directory_fd, name.c_str()) != 0) {
    saved = errno;
    ::unlinkat(directory_fd, temporary.c_str(), 0);
    errno = saved;
    throw system_error("cannot replace", shown);
  }
}

}  // namespace

// Writes `content` to `name` in `directory_fd` through a temporary file in the same
// directory, renamed into place: `name` is at every moment the old file or the whole
// new one. Messages name the path `head` + `name` (head: the directory as the user
// gave it).
void write_atomically(int directory_fd, const std::string& name, std::string_view content,
                      std::string_view head) {
  const std::string shown = std::string(head) + name;
  std::string temporary;
  const int fd = create_temporary(directory_fd, name, temporary, shown);
  close_and_replace(directory_fd, fd, write_all(fd, content), temporary, name, shown);
}

namespace {

// True when the two files hold the same bytes (read in blocks, never whole).
bool same_contents(int directory_fd, const char* a, const char* b) {
  const int fa = ::openat(directory_fd, a, O_RDONLY | O_CLOEXEC | O_NONBLOCK);
  if (fa < 0) return false;
  const int fb = ::openat(directory_fd, b, O_RDONLY | O_CLOEXEC);
  if (fb < 0) {
    ::close(fa);
    return false;
  }
  struct stat sa, sb;
  bool same = ::fstat(fa, &sa) == 0 && ::fstat(fb, &sb) == 0 && S_ISREG(sa.st_mode) &&
              sa.st_size == sb.st_size;
  std::vector<char> ba(1 << 16), bb(1 << 16);
  while (same) {
    const ssize_t na = ::read(fa, ba.data(), ba.size());
    const ssize_t nb = na > 0 ? ::read(fb, bb.data(), static_cast<std::size_t>(na)) : 0;
    if (na <= 0) {
      same = na == 0;
      break;
    }
    same = nb == na && std::memcmp(ba.data(), bb.data(), static_cast<std::size_t>(na)) == 0;
  }
  ::close(fa);
  ::close(fb);
  return same;
}

}  // namespace

// Writes a file that does not exist yet: into an unnamed file in the directory
// (O_TMPFILE), linked under `name` once complete, so the name appears whole or not at
// all, and a killed run leaves nothing behind. One directory entry is made, where a
// temporary name and a rename make two and remove one. Returns false, having written
// nothing visible, where the filesystem has no O_TMPFILE or /proc is missing, or
// `name` turned out to exist: then write_atomically() is the way.
bool write_new_file(int directory_fd, const std::string& name, std::string_view content,
                    std::string_view head) {
  const auto shown = [&] { return std::string(head) + name; };
  const int fd = ::openat(directory_fd, ".", O_TMPFILE | O_WRONLY | O_CLOEXEC, 0666);
  if (fd < 0) {
    if (errno == EOPNOTSUPP || errno == EISDIR || errno == EINVAL) return false;
    throw system_error("cannot create a file beside", shown());
  }
  if (!write_all(fd, content)) {
    const int saved = errno;
    ::close(fd);
    errno = saved;
    throw system_error("cannot write", shown());
  }
  // linkat(fd, "", AT_EMPTY_PATH) needs CAP_DAC_READ_SEARCH; the /proc link does not,
  // but costs a walk through /proc. The first that fails with ENOENT is not tried again.
  static bool empty_path_works = true;
  int linked = -1;
  if (empty_path_works) {
    linked = ::linkat(fd, "", directory_fd, name.c_str(), AT_EMPTY_PATH);
    if (linked != 0 && errno == ENOENT) empty_path_works = false;
  }
  if (linked != 0 && !empty_path_works) {
    const std::string self = "/proc/self/fd/" + std::to_string(fd);
    linked = ::linkat(AT_FDCWD, self.c_str(), directory_fd, name.c_str(), AT_SYMLINK_FOLLOW);
  }
  if (linked != 0) {
    const int saved = errno;
    ::close(fd);
    if (saved == EEXIST || saved == ENOENT) return false;  // appeared meanwhile; no /proc
    errno = saved;
    throw system_error("cannot write", shown());
  }
  // close() can report a failed write (NFS, a full disk): the name is new, so taking
  // it away again leaves the directory as it was.
  if (::close(fd) != 0) {
    const int saved = errno;
    ::unlinkat(directory_fd, name.c_str(), 0);
    errno = saved;
    throw system_error("cannot write", shown());
  }
  return true;
}

int open_directory(const std::string& directory) {
  const int fd = ::open(directory.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
  if (fd < 0) throw system_error("cannot open the directory", directory);
  return fd;
}

bool is_temporary_suffix(std::string_view s) {
  if (s.size() != kTemporarySuffix) return false;
  for (const char c : s) {
    if (!std::isalnum(static_cast<unsigned char>(c))) return false;
  }
  return true;
}

WriteResult write_file_if_changed(const std::string& path, std::string_view content) {
  const std::string name = name_part(path);
  const std::string_view head = std::string_view(path).substr(0, path.size() - name.size());
  const int directory_fd = open_directory(prefix_directory(path));
  std::string scratch;
  try {
    if (holds_exactly(directory_fd, name.c_str(), content, scratch)) {
      ::close(directory_fd);
      return WriteResult::unchanged;
    }
    write_atomically(directory_fd, name, content, head);
  } catch (...) {
    ::close(directory_fd);
    throw;
  }
  ::close(directory_fd);
  return WriteResult::written;
}

StagedFile::StagedFile(const std::string& path)
    : to_stdout_(path == "-"), shown_(to_stdout_ ? "standard output" : path) {
  if (to_stdout_) {
    fd_ = STDOUT_FILENO;
    return;
  }
  name_ = name_part(path);
  create_directories(prefix_directory(path));
  directory_fd_ = open_directory(prefix_directory(path));
  try {
    // The temporaries of a run that was killed before its commit: one a table, so a
    // run that fails over and over leaves at most one.
    const std::string stale = name_ + std::string(kTemporaryMark);
    for (const auto& entry : std::filesystem::directory_iterator(prefix_directory(path))) {
      const std::string other = entry.path().filename().string();
      if (other.compare(0, stale.size(), stale) == 0 &&
          is_temporary_suffix(std::string_view(other).substr(stale.size()))) {
        ::unlinkat(directory_fd_, other.c_str(), 0);
      }
    }
    fd_ = create_temporary(directory_fd_, name_, temporary_, shown_);
  } catch (...) {
    ::close(directory_fd_);
    throw;
  }
}

StagedFile::~StagedFile() {
  if (to_stdout_) return;
  if (fd_ >= 0) {
    ::close(fd_);
    ::unlinkat(directory_fd_, temporary_.c_str(), 0);
  }
  ::close(directory_fd_);
}

void StagedFile::flush() {
  write_out(buffer_);
  buffer_.clear();
}

void StagedFile::write_out(std::string_view text) {
  if (!write_all(fd_, text)) {
    if (to_stdout_) {
      throw std::runtime_error(std::string("cannot write to standard output: ") +
                               std::strerror(errno));
    }
    throw system_error("cannot write", shown_);
  }
}

WriteResult StagedFile::commit() {
  if (to_stdout_) {
    flush();
    return WriteResult::written;
  }
  const bool ok = write_all(fd_, buffer_);
  buffer_.clear();
  const int fd = fd_;
  fd_ = -1;  // closed below, whatever happens
  if (ok && same_contents(directory_fd_, name_.c_str(), temporary_.c_str())) {
    ::close(fd);
    ::unlinkat(directory_fd_, temporary_.c_str(), 0);
    return WriteResult::unchanged;
  }
  close_and_replace(directory_fd_, fd, ok, temporary_, name_, shown_);
  return WriteResult::written;
}

}  // namespace keyframe
