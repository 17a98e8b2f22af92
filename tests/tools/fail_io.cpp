// LD_PRELOAD shim: makes close() of a frame being written fail, as close() may on NFS
// or a full disk when the data is written back late. KF_FAIL_CLOSE_AT=N fails the Nth
// close (counting from 1) of a file descriptor open for writing a frame, with EIO,
// after really closing it.
#include <dlfcn.h>
#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstdlib>
#include <cstring>

extern "C" int close(int fd) {
  using Close = int (*)(int);
  static const Close real_close = reinterpret_cast<Close>(dlsym(RTLD_NEXT, "close"));
  static int count = 0;
  char link[64];
  char path[4096];
  std::snprintf(link, sizeof link, "/proc/self/fd/%d", fd);
  const ssize_t n = readlink(link, path, sizeof path - 1);
  bool temporary = false;
  if (n > 0) {
    path[n] = '\0';
    const int flags = fcntl(fd, F_GETFL);
    // Frames go through a temporary name or an unnamed O_TMPFILE ("/dir/#123 (deleted)");
    // the template copy (".inc") and standard streams (not paths) are left alone.
    temporary = flags >= 0 && (flags & O_ACCMODE) != O_RDONLY && path[0] == '/' &&
                std::strstr(path, ".inc") == nullptr;
  }
  const int result = real_close(fd);
  const char* at = std::getenv("KF_FAIL_CLOSE_AT");
  if (temporary && at != nullptr && ++count == std::atoi(at)) {
    errno = EIO;
    return -1;
  }
  return result;
}
