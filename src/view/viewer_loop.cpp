// The window's loop (viewer_loop.hpp): waits on events when nothing moves, draws at the
// display's rate when playing, and reloads when a file settles; S's and P's pictures.
#include "viewer_loop.hpp"

#include <epoxy/gl.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <sstream>
#include <thread>

#include "backends/imgui_impl_sdl.h"
#include "gl_leak_scope.hpp"
#include "keyframe/view/reload_report.hpp"
#include "png_image.hpp"
#include "viewer_session.hpp"

namespace keyframe::view {

namespace {

PlaybackRange range_of(const ViewedAnimation& animation) {
  return {animation.start(), animation.end(), animation.timing().fps};
}

}  // namespace

double wall_clock() {
  using namespace std::chrono;
  return duration<double>(steady_clock::now().time_since_epoch()).count();
}

ViewerLoop::ViewerLoop(const AnimationOptions& options, std::unique_ptr<ViewedAnimation> animation,
                       double start, GlWindow& window)
    : options_(options),
      animation_(std::move(animation)),
      window_(window),
      clock_(range_of(*animation_)),
      trail_(options.trail) {
  renderer_.set_animation(*animation_);
  const double now = wall_clock();
  clock_.seek(start, now);
  // --at or --at-frame: that moment, paused; otherwise it plays.
  if (!options.at_time && !options.at_frame) clock_.play(now);
  set_title();
}

int ViewerLoop::run(Uint32 reload_event) {
  bool quit = false;
  double last_draw = 0;
  // Frames still to draw after the last change: a window ImGui sizes to its contents
  // is hidden in its first frame, measured, then placed by that size in the next, so
  // the layout settles in the third.
  constexpr int kSettleFrames = 3;
  int redraw = kSettleFrames;
  PovraySnapshot::State last_render = PovraySnapshot::State::idle;
  bool was_busy = false;
  while (!quit) {
    clock_.update(wall_clock());
    // POV-Ray's picture (or its failure) is shown as soon as it comes.
    const PovraySnapshot::State render = snapshot_.poll();
    if (render != last_render) redraw = kSettleFrames;
    last_render = render;
    const bool busy = clock_.playing() || dragging_ || render == PovraySnapshot::State::rendering;
    // What stopped on its own (playback at the end without loop) is drawn where it
    // stopped.
    if (was_busy && !busy) redraw = std::max(redraw, 1);
    was_busy = busy;
    SDL_Event event;
    // Idle, it sleeps until something happens (nothing is drawn for a timeout); while
    // something moves, it only takes what has come.
    bool have =
        busy || redraw > 0 ? SDL_PollEvent(&event) != 0 : SDL_WaitEventTimeout(&event, 1000) != 0;
    while (have) {
      redraw = kSettleFrames;
      if (event.type == reload_event) {
        reload();
      } else {
        ImGui_ImplSDL2_ProcessEvent(&event);
        quit = handle(event) || quit;
      }
      have = SDL_PollEvent(&event) != 0;
    }
    if (quit) break;
    if (!busy && redraw == 0) continue;
    if (redraw > 0) --redraw;
    clock_.update(wall_clock());
    draw();
    // No faster than the display; at 60 Hz where swaps do not wait for it.
    const double interval = 1.0 / refresh_rate();
    const double since = wall_clock() - last_draw;
    if (since < interval) {
      std::this_thread::sleep_for(std::chrono::duration<double>(interval - since));
    }
    last_draw = wall_clock();
  }
  return kExitSuccess;
}

double ViewerLoop::refresh_rate() const {
  SDL_DisplayMode mode;
  const int display = SDL_GetWindowDisplayIndex(window_.window());
  if (display >= 0 && SDL_GetCurrentDisplayMode(display, &mode) == 0 && mode.refresh_rate > 0) {
    return std::min(mode.refresh_rate, 240);
  }
  return 60;
}

void ViewerLoop::set_title() {
  SDL_SetWindowTitle(window_.window(), ("keyframe: " + describe(*animation_)).c_str());
}

void ViewerLoop::time_changed() {
  if (picture_texture_ && std::abs(clock_.time() - picture_time_) > 1e-12) drop_picture();
}

void ViewerLoop::drop_picture() {
  if (picture_texture_) renderer_.delete_texture(picture_texture_);
  picture_texture_ = 0;
  side_by_side_ = false;
}

void ViewerLoop::reload() {
  std::ostringstream messages;
  Loaded loaded = load_viewed(options_, messages);
  if (!loaded.animation) {
    const FailedReload failed = failed_reload(messages.str());
    std::cerr << failed.error_line << std::flush;
    banner_ = failed.banner;
    return;
  }
  animation_ = std::move(loaded.animation);
  renderer_.set_animation(*animation_);
  clock_.set_range(range_of(*animation_), wall_clock());
  banner_.clear();
  drop_picture();
  snapshot_.cancel();
  set_title();
  std::cerr << reloaded_line(describe(*animation_), messages.str()) << std::flush;
}

DrawRequest ViewerLoop::request(double aspect) {
  const double t = clock_.time();
  return orbit_view_ ? orbit_request(*animation_, t, aspect, orbit_)
                     : animation_request(*animation_, t, aspect, trail_);
}

// S: the 3D view alone, at the window's size, as a new file here.
void ViewerLoop::save_view() {
  int w = 0, h = 0;
  SDL_GL_GetDrawableSize(window_.window(), &w, &h);
  if (w <= 0 || h <= 0) return;
  const std::string stem = options_.input_path == "-"
                               ? std::string("stdin")
                               : std::filesystem::path(options_.input_path).stem().string();
  std::string name;
  for (int n = 1;; ++n) {
    char number[16];
    std::snprintf(number, sizeof number, "%04d", n);
    name = stem + "-view-" + number + ".png";
    std::error_code error;
    if (!std::filesystem::exists(name, error)) break;
  }
  try {
    RgbaImage image;
    image.width = w;
    image.height = h;
    image.pixels = renderer_.draw_to_pixels(request(static_cast<double>(w) / h), w, h);
    write_png(name, image);
    std::cout << "keyframe: saved " << name << '\n' << std::flush;
  } catch (const std::exception& e) {
    std::cerr << "keyframe: error: " << e.what() << '\n' << std::flush;
  }
}

// P: POV-Ray's frame of this moment, at the window's size.
void ViewerLoop::render_moment() {
  int w = 0, h = 0;
  SDL_GL_GetDrawableSize(window_.window(), &w, &h);
  if (w <= 0 || h <= 0) return;
  clock_.pause(wall_clock());
  drop_picture();
  render_start_ = wall_clock();
  if (!snapshot_.start(*animation_, clock_.time(), trail_, w, h)) {
    std::cerr << "keyframe: error: " << snapshot_.error() << '\n' << std::flush;
  }
}

void ViewerLoop::take_snapshot() {
  const PovraySnapshot::State state = snapshot_.poll();
  if (state == PovraySnapshot::State::done) {
    const double t = snapshot_.time();
    RgbaImage picture = snapshot_.take_picture();
    if (std::abs(t - clock_.time()) <= 1e-12) {
      picture_texture_ = renderer_.make_texture(picture.pixels, picture.width, picture.height);
      picture_time_ = t;
      std::cout << "keyframe: POV-Ray's frame of " << short_number(t, 6) << " s, " << picture.width
                << "x" << picture.height << ", in " << short_number(wall_clock() - render_start_, 3)
                << " s\n"
                << std::flush;
    }
  } else if (state == PovraySnapshot::State::failed) {
    std::cerr << "keyframe: error: " << snapshot_.error() << '\n' << std::flush;
    snapshot_.cancel();
  }
}

void ViewerLoop::draw() {
  const GlLeakScope gl_calls;
  take_snapshot();
  int w = 0, h = 0;
  SDL_GL_GetDrawableSize(window_.window(), &w, &h);
  if (w <= 0 || h <= 0) return;  // minimised: nothing to draw into
  glBindFramebuffer(GL_FRAMEBUFFER, 0);
  if (picture_texture_ && side_by_side_) {
    // Each half keeps the planned shape, letterboxed.
    const int half = w / 2;
    const double aspect = animation_->plan().scene.aspect;
    int vw = half, vh = static_cast<int>(half / aspect);
    if (vh > h) {
      vh = h;
      vw = static_cast<int>(h * aspect);
    }
    const int y = (h - vh) / 2;
    glViewport(0, 0, w, h);
    glClearColor(0.1f, 0.1f, 0.1f, 1);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    renderer_.draw(request(static_cast<double>(vw) / vh), (half - vw) / 2, y, vw, vh);
    renderer_.draw_picture(picture_texture_, half + (half - vw) / 2, y, vw, vh);
  } else if (picture_texture_) {
    renderer_.draw_picture(picture_texture_, 0, 0, w, h);
  } else {
    renderer_.draw(request(static_cast<double>(w) / h), 0, 0, w, h);
  }
  draw_overlay();
  SDL_GL_SwapWindow(window_.window());
}

}  // namespace keyframe::view
