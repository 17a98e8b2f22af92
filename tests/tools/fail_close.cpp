// LD_PRELOAD shim: makes close() of a keyframe temporary frame fail, as close() may on
// NFS or a full disk when the data is written back late. KF_FAIL_CLOSE_AT=N fails the
// Nth such close (counting from 1) with EIO, after really closing the descriptor.
#include <dlfcn.h>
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
    temporary = std::strstr(path, ".pov.tmp.") != nullptr;
  }
  const int result = real_close(fd);
  const char* at = std::getenv("KF_FAIL_CLOSE_AT");
  if (temporary && at != nullptr && ++count == std::atoi(at)) {
    errno = EIO;
    return -1;
  }
  return result;
}
