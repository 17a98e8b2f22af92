// Mesa's GL on a machine without a GPU (llvmpipe) compiles shader variants with LLVM on
// the first draws and keeps what it allocates until the process ends. That code has no
// frame pointers, so LeakSanitizer (make sanitize) can neither unwind to it nor be told
// by a suppression to leave it out. Under the sanitizers, what is allocated while the
// viewer is inside GL, SDL's window or Dear ImGui's drawing is therefore not tracked
// (ASan still checks every access); the viewer's own allocations elsewhere are.
#pragma once

#if defined(__SANITIZE_ADDRESS__)
#define KF_VIEW_LSAN 1
#elif defined(__has_feature)
#if __has_feature(address_sanitizer)
#define KF_VIEW_LSAN 1
#endif
#endif

#ifdef KF_VIEW_LSAN
#include <sanitizer/lsan_interface.h>
#endif

namespace keyframe::view {

class GlLeakScope {
 public:
#ifdef KF_VIEW_LSAN
  GlLeakScope() { __lsan_disable(); }
  ~GlLeakScope() { __lsan_enable(); }
#else
  // Not trivial, so that a scope holding one is not an unused variable.
  GlLeakScope() {}
  ~GlLeakScope() {}
#endif
  GlLeakScope(const GlLeakScope&) = delete;
  GlLeakScope& operator=(const GlLeakScope&) = delete;
};

}  // namespace keyframe::view
