// Reading an input file whole.
#include "keyframe/base/input_file.hpp"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <stdexcept>

#include "keyframe/base/file_paths.hpp"

namespace keyframe {

namespace {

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

}  // namespace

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

}  // namespace keyframe
