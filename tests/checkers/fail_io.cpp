// LD_PRELOAD shim: file system failures on demand, for the write-error tests.
//   KF_FAIL_CLOSE_AT=N     the Nth close() (counting from 1) of a descriptor open for
//                          writing a frame fails with EIO, after really closing it, as
//                          close() may on NFS when the data is written back late.
//   KF_FAIL_WRITE_AFTER=B  writes to files fail with ENOSPC once B bytes are written in
//                          all (the write that crosses B is short): a full disk.
//   KF_FAIL_CREATE=1       every open() for writing fails with EROFS: a read-only
//                          file system.
// The real file system cases (a full and a read-only tmpfs) need a mount; these stand
// in for them where a test may not mount.
#include <dlfcn.h>
#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstdarg>
#include <cstdio>
#include <cstdlib>
#include <cstring>

namespace {

template <typename F>
F real(const char* name) {
  return reinterpret_cast<F>(dlsym(RTLD_NEXT, name));
}

// The path a descriptor names, or "" (a pipe or terminal has no "/..." path).
bool path_of(int fd, char* path, std::size_t size) {
  char link[64];
  std::snprintf(link, sizeof link, "/proc/self/fd/%d", fd);
  const ssize_t n = readlink(link, path, size - 1);
  if (n <= 0) return false;
  path[n] = '\0';
  return path[0] == '/';
}

bool writes(int flags) {
  return (flags & O_ACCMODE) != O_RDONLY || (flags & O_CREAT) != 0 ||
         (flags & O_TMPFILE) == O_TMPFILE;
}

bool creation_fails(int flags) {
  if (std::getenv("KF_FAIL_CREATE") == nullptr || !writes(flags)) return false;
  errno = EROFS;
  return true;
}

mode_t mode_argument(int flags, va_list args) {
  return (flags & O_CREAT) != 0 || (flags & O_TMPFILE) == O_TMPFILE ? va_arg(args, mode_t) : 0;
}

}  // namespace

extern "C" int close(int fd) {
  using Close = int (*)(int);
  static const Close real_close = real<Close>("close");
  static int count = 0;
  char path[4096];
  bool temporary = false;
  if (path_of(fd, path, sizeof path)) {
    const int flags = fcntl(fd, F_GETFL);
    // Frames go through a temporary name or an unnamed O_TMPFILE ("/dir/#123 (deleted)");
    // the template copy (".inc") is left alone.
    temporary =
        flags >= 0 && (flags & O_ACCMODE) != O_RDONLY && std::strstr(path, ".inc") == nullptr;
  }
  const int result = real_close(fd);
  const char* at = std::getenv("KF_FAIL_CLOSE_AT");
  if (temporary && at != nullptr && ++count == std::atoi(at)) {
    errno = EIO;
    return -1;
  }
  return result;
}

extern "C" ssize_t write(int fd, const void* data, size_t size) {
  using Write = ssize_t (*)(int, const void*, size_t);
  static const Write real_write = real<Write>("write");
  static unsigned long long written = 0;
  const char* after = std::getenv("KF_FAIL_WRITE_AFTER");
  char path[4096];
  if (after == nullptr || !path_of(fd, path, sizeof path)) return real_write(fd, data, size);
  const unsigned long long limit = std::strtoull(after, nullptr, 10);
  if (written >= limit) {
    errno = ENOSPC;
    return -1;
  }
  if (size > limit - written) size = static_cast<size_t>(limit - written);
  const ssize_t n = real_write(fd, data, size);
  if (n > 0) written += static_cast<unsigned long long>(n);
  return n;
}

extern "C" int open(const char* path, int flags, ...) {
  using Open = int (*)(const char*, int, ...);
  static const Open real_open = real<Open>("open");
  va_list args;
  va_start(args, flags);
  const mode_t mode = mode_argument(flags, args);
  va_end(args);
  if (creation_fails(flags)) return -1;
  return real_open(path, flags, mode);
}

extern "C" int openat(int directory, const char* path, int flags, ...) {
  using OpenAt = int (*)(int, const char*, int, ...);
  static const OpenAt real_openat = real<OpenAt>("openat");
  va_list args;
  va_start(args, flags);
  const mode_t mode = mode_argument(flags, args);
  va_end(args);
  if (creation_fails(flags)) return -1;
  return real_openat(directory, path, flags, mode);
}
