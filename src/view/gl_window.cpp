// SDL2's window and GL context.
#include "gl_window.hpp"

#include <wayland-client.h>

#include <cstdint>
#include <cstdlib>
#include <cstring>

#include "gl_leak_scope.hpp"

namespace keyframe::view {

namespace {

// What to do where SDL cannot use the Wayland compositor.
constexpr const char* kX11WayOut =
    "; run it on X11 instead: SDL_VIDEODRIVER=x11 with DISPLAY set (under a Wayland "
    "desktop, Xwayland's)";

std::string sdl_error() {
  const char* error = SDL_GetError();
  return error && *error ? error : "no reason given";
}

// Whether SDL would try Wayland for this window: asked for by SDL_VIDEODRIVER, or the
// only display there is (our hint tries X11 first).
bool wayland_would_be_tried() {
  const char* driver = std::getenv("SDL_VIDEODRIVER");
  if (driver) return std::strstr(driver, "wayland") != nullptr;
  const char* x11 = std::getenv("DISPLAY");
  return (!x11 || !*x11) && std::getenv("WAYLAND_DISPLAY");
}

// SDL before 2.30 dereferences a null pointer in SDL_Init on a compositor that offers
// no seat (no keyboard, no pointer: a headless or kiosk compositor; SDL issue 8898).
// So the compositor is asked first. Empty when it offers one, or cannot be reached
// (SDL then says why); otherwise what to tell the user.
std::string wayland_seat_problem() {
  SDL_version linked;
  SDL_GetVersion(&linked);
  if (SDL_VERSIONNUM(linked.major, linked.minor, linked.patch) >= SDL_VERSIONNUM(2, 30, 0)) {
    return "";
  }
  wl_display* display = wl_display_connect(nullptr);
  if (!display) return "";
  bool seat = false;
  static const wl_registry_listener listener = {
      [](void* data, wl_registry*, std::uint32_t, const char* interface, std::uint32_t) {
        if (std::strcmp(interface, wl_seat_interface.name) == 0) *static_cast<bool*>(data) = true;
      },
      [](void*, wl_registry*, std::uint32_t) {}};
  wl_registry* registry = wl_display_get_registry(display);
  wl_registry_add_listener(registry, &listener, &seat);
  const bool answered = wl_display_roundtrip(display) >= 0;
  wl_registry_destroy(registry);
  wl_display_disconnect(display);
  if (!answered || seat) return "";
  return "the Wayland compositor offers no seat (no keyboard or pointer), and SDL " +
         std::to_string(linked.major) + "." + std::to_string(linked.minor) + "." +
         std::to_string(linked.patch) + " cannot open a window without one" + kX11WayOut;
}

}  // namespace

GlWindow::GlWindow(const std::string& title, int width, int height, bool offscreen) {
  const GlLeakScope gl_calls;
  if (offscreen) {
    SDL_SetHint(SDL_HINT_VIDEODRIVER, "offscreen");
  } else if (!std::getenv("SDL_VIDEODRIVER")) {
    // Without a display SDL would fall back to its offscreen driver, whose window no
    // one sees: only a real display will do.
    SDL_SetHint(SDL_HINT_VIDEODRIVER, "x11,wayland");
    if (!std::getenv("DISPLAY") && !std::getenv("WAYLAND_DISPLAY")) {
      throw WindowError("no display: neither DISPLAY nor WAYLAND_DISPLAY is set");
    }
  }
  const bool wayland = !offscreen && wayland_would_be_tried();
  if (wayland) {
    const std::string problem = wayland_seat_problem();
    if (!problem.empty()) throw WindowError(problem);
  }
  // Keys and the mouse only: no sound, no game controllers.
  if (SDL_Init(SDL_INIT_VIDEO | SDL_INIT_EVENTS | SDL_INIT_TIMER) != 0) {
    throw WindowError(sdl_error() + (wayland ? kX11WayOut : ""));
  }
  // SDL_VIDEODRIVER=offscreen (or dummy) in the environment would give a window no one
  // sees, which plays until it is killed.
  const std::string driver = SDL_GetCurrentVideoDriver() ? SDL_GetCurrentVideoDriver() : "";
  if (!offscreen && (driver == "offscreen" || driver == "dummy")) {
    SDL_Quit();
    throw WindowError("no display: SDL's video driver is " + driver);
  }
  SDL_GL_SetAttribute(SDL_GL_CONTEXT_MAJOR_VERSION, 3);
  SDL_GL_SetAttribute(SDL_GL_CONTEXT_MINOR_VERSION, 3);
  SDL_GL_SetAttribute(SDL_GL_CONTEXT_PROFILE_MASK, SDL_GL_CONTEXT_PROFILE_CORE);
  SDL_GL_SetAttribute(SDL_GL_DOUBLEBUFFER, 1);
  SDL_GL_SetAttribute(SDL_GL_DEPTH_SIZE, 24);
  SDL_GL_SetAttribute(SDL_GL_STENCIL_SIZE, 8);  // the shadow's pass
  SDL_GL_SetAttribute(SDL_GL_MULTISAMPLEBUFFERS, offscreen ? 0 : 1);
  SDL_GL_SetAttribute(SDL_GL_MULTISAMPLESAMPLES, offscreen ? 0 : 4);
  Uint32 flags = SDL_WINDOW_OPENGL;
  flags |= offscreen ? SDL_WINDOW_HIDDEN : (SDL_WINDOW_RESIZABLE | SDL_WINDOW_ALLOW_HIGHDPI);
  window_ = SDL_CreateWindow(title.c_str(), SDL_WINDOWPOS_CENTERED, SDL_WINDOWPOS_CENTERED, width,
                             height, flags);
  if (!window_ && !offscreen) {
    // A display without multisampled visuals (some X servers): without it.
    SDL_GL_SetAttribute(SDL_GL_MULTISAMPLEBUFFERS, 0);
    SDL_GL_SetAttribute(SDL_GL_MULTISAMPLESAMPLES, 0);
    window_ = SDL_CreateWindow(title.c_str(), SDL_WINDOWPOS_CENTERED, SDL_WINDOWPOS_CENTERED, width,
                               height, flags);
  }
  if (!window_) {
    const std::string reason = sdl_error();
    SDL_Quit();
    throw WindowError(reason);
  }
  context_ = SDL_GL_CreateContext(window_);
  if (!context_) {
    const std::string reason = "no OpenGL 3.3 context: " + sdl_error();
    SDL_DestroyWindow(window_);
    SDL_Quit();
    throw WindowError(reason);
  }
  SDL_GL_MakeCurrent(window_, context_);
  vsync_ = !offscreen && SDL_GL_SetSwapInterval(1) == 0;
}

GlWindow::~GlWindow() {
  const GlLeakScope gl_calls;
  SDL_GL_DeleteContext(context_);
  SDL_DestroyWindow(window_);
  SDL_Quit();
}

}  // namespace keyframe::view
