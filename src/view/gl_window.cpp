// SDL2's window and GL context.
#include "gl_window.hpp"

#include <cstdlib>
#include <cstring>

#include "gl_leak_scope.hpp"

namespace keyframe::view {

namespace {

std::string sdl_error() {
  const char* error = SDL_GetError();
  return error && *error ? error : "no reason given";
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
  // Keys and the mouse only: no sound, no game controllers.
  if (SDL_Init(SDL_INIT_VIDEO | SDL_INIT_EVENTS | SDL_INIT_TIMER) != 0) {
    throw WindowError(sdl_error());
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
