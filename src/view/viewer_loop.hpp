// The window's viewer: its state, the loop that waits on events when nothing moves and
// draws at the display's rate when playing (viewer_loop.cpp), the keys and the mouse
// (viewer_keys.cpp) and the overlay (viewer_overlay.cpp). Needs the window's GL context
// and Dear ImGui's (run_window, viewer_window.cpp).
#pragma once

#include <SDL.h>

#include <memory>
#include <string>

#include "gl_renderer.hpp"
#include "gl_window.hpp"
#include "keyframe/load/animation_options.hpp"
#include "keyframe/view/playback_clock.hpp"
#include "keyframe/view/viewed_animation.hpp"
#include "povray_snapshot.hpp"
#include "view_requests.hpp"

namespace keyframe::view {

// Seconds on a steady clock: the playback clock's and the watcher's time.
double wall_clock();

// A number for the overlay and the console: a few significant digits, not a scene's
// ten decimals.
std::string short_number(double v, int digits = 4);

class ViewerLoop {
 public:
  ViewerLoop(const AnimationOptions& options, std::unique_ptr<ViewedAnimation> animation,
             double start, GlWindow& window);

  // Until the window is closed, Q or Esc: exit status 0. `reload_event` is the watcher's.
  int run(Uint32 reload_event);

 private:
  // viewer_loop.cpp
  double refresh_rate() const;
  void set_title();
  void time_changed();  // every moment but the one POV-Ray rendered hides its picture
  void drop_picture();
  void reload();
  DrawRequest request(double aspect);
  void save_view();
  void render_moment();
  void take_snapshot();
  void draw();

  // viewer_keys.cpp: an event; true to quit.
  bool handle(const SDL_Event& event);
  void handle_mouse(const SDL_Event& event);
  bool handle_key(SDL_Keycode key);
  void seek_key(SDL_Keycode key);  // PageUp, PageDown
  bool on_timeline(int y) const;
  void scrub(int x);

  // viewer_overlay.cpp
  void draw_overlay();
  void draw_status();
  void draw_labels(float width, float height);
  void draw_banner(float width);
  void draw_help(float width, float height);
  void draw_timeline(float width, float height);

  // The timeline: a strip along the bottom of the window.
  static constexpr float kTimelineHeight = 34;
  static constexpr float kTimelineMargin = 12;
  // The status lists this many objects' keys at most.
  static constexpr std::size_t kStatusObjects = 8;

  const AnimationOptions& options_;
  std::unique_ptr<ViewedAnimation> animation_;
  GlWindow& window_;
  Renderer renderer_;
  PlaybackClock clock_;
  PovraySnapshot snapshot_;
  OrbitCamera orbit_;
  std::string banner_;
  unsigned picture_texture_ = 0;
  double picture_time_ = 0;
  double render_start_ = 0;
  bool trail_ = false;
  bool orbit_view_ = false;
  bool help_ = false;
  bool side_by_side_ = false;
  bool dragging_ = false;
  bool dragging_timeline_ = false;
};

}  // namespace keyframe::view
