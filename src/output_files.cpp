// File stage: names, reading the input, and writing frames atomically.
#include "keyframe/output_files.hpp"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cctype>
#include <cerrno>
#include <cstring>
#include <filesystem>
#include <stdexcept>
#include <vector>

namespace keyframe {

namespace {

std::runtime_error system_error(const std::string& what, const std::string& path) {
  return std::runtime_error(what + " '" + path + "': " + std::strerror(errno));
}

// Reads everything from an open descriptor; false on a read error (errno set).
bool read_all(int fd, std::string& out) {
  char buffer[1 << 16];
  for (;;) {
    const ssize_t n = ::read(fd, buffer, sizeof buffer);
    if (n == 0) return true;
    if (n < 0) {
      if (errno == EINTR) continue;
      return false;
    }
    out.append(buffer, static_cast<std::size_t>(n));
  }
}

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

// True when `path` is a regular file holding exactly `content`.
bool holds_exactly(const std::string& path, std::string_view content) {
  const int fd = ::open(path.c_str(), O_RDONLY | O_CLOEXEC);
  if (fd < 0) return false;
  struct stat info;
  bool same = ::fstat(fd, &info) == 0 && S_ISREG(info.st_mode) &&
              static_cast<std::size_t>(info.st_size) == content.size();
  if (same) {
    std::string existing;
    existing.reserve(content.size());
    same = read_all(fd, existing) && existing == content;
  }
  ::close(fd);
  return same;
}

// mkstemp makes files 0600; a frame should get the mode any new file would.
mode_t new_file_mode() {
  static const mode_t mode = [] {
    const mode_t mask = ::umask(0);
    ::umask(mask);
    return static_cast<mode_t>(0666 & ~mask);
  }();
  return mode;
}

}  // namespace

int frame_number_digits(std::uint64_t frame_count) {
  int digits = 1;
  for (std::uint64_t last = frame_count > 0 ? frame_count - 1 : 0; last >= 10; last /= 10) {
    ++digits;
  }
  return digits < 4 ? 4 : digits;
}

std::string frame_path(std::string_view prefix, std::uint64_t index, int digits) {
  std::string number = std::to_string(index);
  std::string path(prefix);
  if (static_cast<int>(number.size()) < digits) path.append(digits - number.size(), '0');
  path += number;
  path += ".pov";
  return path;
}

std::string prefix_directory(std::string_view prefix) {
  const std::size_t slash = prefix.rfind('/');
  if (slash == std::string_view::npos) return ".";
  if (slash == 0) return "/";
  return std::string(prefix.substr(0, slash));
}

namespace {

constexpr std::string_view kTemporaryMark = ".tmp.";
constexpr std::size_t kTemporarySuffix = 6;  // mkstemp's XXXXXX

bool all_digits(std::string_view s) {
  return !s.empty() && s.find_first_not_of("0123456789") == std::string_view::npos;
}

bool is_alphanumeric(std::string_view s) {
  for (const char c : s) {
    if (!std::isalnum(static_cast<unsigned char>(c))) return false;
  }
  return true;
}

// What a directory entry named `name` is to a run with prefix stem `stem`.
enum class EntryKind { other, frame, temporary };

EntryKind classify(std::string_view name, std::string_view stem, std::string_view& number) {
  if (name.substr(0, stem.size()) != stem) return EntryKind::other;
  std::string_view rest = name.substr(stem.size());
  const std::size_t digits_end = rest.find_first_not_of("0123456789");
  number = rest.substr(0, digits_end);
  if (!all_digits(number)) return EntryKind::other;
  const std::string_view extension = rest.substr(number.size());
  if (extension == ".pov" || extension == ".png") return EntryKind::frame;
  // A temporary frame that a killed run left: PREFIX + digits + ".pov.tmp." + 6 characters.
  const std::string_view mark = extension.substr(0, 4 + kTemporaryMark.size());
  const std::string_view suffix = extension.substr(mark.size());
  if (mark.substr(0, 4) == ".pov" && mark.substr(4) == kTemporaryMark &&
      suffix.size() == kTemporarySuffix && is_alphanumeric(suffix)) {
    return EntryKind::temporary;
  }
  return EntryKind::other;
}

}  // namespace

std::size_t remove_stale_frames(const std::string& prefix, std::uint64_t frame_count, int digits) {
  namespace fs = std::filesystem;
  const std::string directory = prefix_directory(prefix);
  const std::size_t slash = prefix.rfind('/');
  const std::string stem = slash == std::string::npos ? prefix : prefix.substr(slash + 1);
  std::vector<fs::path> stale;
  std::error_code error;
  for (const auto& entry : fs::directory_iterator(directory, error)) {
    const std::string name = entry.path().filename().string();
    std::string_view number;
    const EntryKind kind = classify(name, stem, number);
    if (kind == EntryKind::other) continue;
    // One of this run's frames: exactly `digits` digits and an index below the count.
    const bool current = kind == EntryKind::frame && static_cast<int>(number.size()) == digits &&
                         number.size() <= 19 && std::stoull(std::string(number)) < frame_count;
    if (!current && entry.is_regular_file()) stale.push_back(entry.path());
  }
  if (error) throw std::runtime_error("cannot list '" + directory + "': " + error.message());
  for (const fs::path& path : stale) {
    if (!fs::remove(path, error) && error) {
      throw std::runtime_error("cannot remove the stale frame '" + path.string() +
                               "': " + error.message());
    }
  }
  return stale.size();
}

void create_directories(const std::string& directory) {
  std::error_code error;
  std::filesystem::create_directories(directory, error);
  if (error) {
    throw std::runtime_error("cannot create directory '" + directory + "': " + error.message());
  }
}

std::string read_input(const std::string& path) {
  std::string text;
  if (path == "-") {
    if (!read_all(STDIN_FILENO, text)) throw system_error("cannot read", "standard input");
    return text;
  }
  const int fd = ::open(path.c_str(), O_RDONLY | O_CLOEXEC);
  if (fd < 0) throw system_error("cannot open", path);
  struct stat info;
  if (::fstat(fd, &info) == 0 && S_ISDIR(info.st_mode)) {
    ::close(fd);
    throw std::runtime_error("'" + path + "' is a directory, not a keyframe file");
  }
  const bool ok = read_all(fd, text);
  const int saved = errno;
  ::close(fd);
  errno = saved;
  if (!ok) throw system_error("cannot read", path);
  return text;
}

WriteResult write_file_if_changed(const std::string& path, std::string_view content) {
  if (holds_exactly(path, content)) return WriteResult::unchanged;
  // Same directory as the target, so the rename below cannot cross filesystems.
  // remove_stale_frames() knows this name: a run killed here leaves it for the next to remove.
  std::string temporary = path + std::string(kTemporaryMark) + std::string(kTemporarySuffix, 'X');
  const int fd = ::mkstemp(temporary.data());
  if (fd < 0) throw system_error("cannot create a file beside", path);
  const bool ok = ::fchmod(fd, new_file_mode()) == 0 && write_all(fd, content);
  int saved = errno;
  // close() can report a failed write (a full disk on some filesystems).
  const bool closed = ::close(fd) == 0;
  if (ok && !closed) saved = errno;
  if (!ok || !closed) {
    ::unlink(temporary.c_str());
    errno = saved;
    throw system_error("cannot write", path);
  }
  if (::rename(temporary.c_str(), path.c_str()) != 0) {
    saved = errno;
    ::unlink(temporary.c_str());
    errno = saved;
    throw system_error("cannot replace", path);
  }
  return WriteResult::written;
}

}  // namespace keyframe
