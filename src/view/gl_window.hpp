// A window with an OpenGL 3.3 core context, through SDL2: on the display (X11 or
// Wayland) for the viewer, or on SDL's offscreen driver (EGL, no display) for
// --screenshot.
#pragma once

#include <SDL.h>

#include <stdexcept>
#include <string>

namespace keyframe::view {

// Why no window could be opened, for "cannot open a window (REASON)".
struct WindowError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

class GlWindow {
 public:
  // Throws WindowError.
  GlWindow(const std::string& title, int width, int height, bool offscreen);
  ~GlWindow();
  GlWindow(const GlWindow&) = delete;
  GlWindow& operator=(const GlWindow&) = delete;

  SDL_Window* window() const { return window_; }
  SDL_GLContext context() const { return context_; }
  // Whether the display synchronises buffer swaps with its refresh (vsync); without
  // it the viewer paces itself at 60 Hz.
  bool vsync() const { return vsync_; }

 private:
  SDL_Window* window_ = nullptr;
  SDL_GLContext context_ = nullptr;
  bool vsync_ = false;
};

}  // namespace keyframe::view
