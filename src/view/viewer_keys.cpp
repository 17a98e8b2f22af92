// The window's keys and mouse (viewer_loop.hpp; the table in docs/viewer.md).
#include <imgui.h>

#include <algorithm>
#include <cmath>

#include "viewer_loop.hpp"

namespace keyframe::view {

bool ViewerLoop::handle(const SDL_Event& event) {
  if (event.type == SDL_QUIT) return true;
  if (event.type == SDL_WINDOWEVENT && event.window.event == SDL_WINDOWEVENT_CLOSE) return true;
  handle_mouse(event);
  if (event.type != SDL_KEYDOWN) return false;
  if (handle_key(event.key.keysym.sym)) return true;
  time_changed();
  return false;
}

// The timeline scrubs; in the orbit view, a drag orbits and the wheel zooms.
void ViewerLoop::handle_mouse(const SDL_Event& event) {
  const ImGuiIO& io = ImGui::GetIO();
  if (event.type == SDL_MOUSEBUTTONDOWN && event.button.button == SDL_BUTTON_LEFT) {
    if (on_timeline(event.button.y)) {
      dragging_timeline_ = true;
      scrub(event.button.x);
    } else if (orbit_view_ && !io.WantCaptureMouse) {
      dragging_ = true;
    }
  }
  if (event.type == SDL_MOUSEBUTTONUP && event.button.button == SDL_BUTTON_LEFT) {
    dragging_ = false;
    dragging_timeline_ = false;
  }
  if (event.type == SDL_MOUSEMOTION) {
    if (dragging_timeline_) scrub(event.motion.x);
    if (dragging_ && orbit_view_) {
      orbit_.yaw += event.motion.xrel * 0.008;
      orbit_.pitch = std::clamp(orbit_.pitch + event.motion.yrel * 0.008, -1.5, 1.5);
    }
  }
  if (event.type == SDL_MOUSEWHEEL && orbit_view_) {
    orbit_.zoom = std::clamp(orbit_.zoom * std::pow(0.9, event.wheel.y), 0.05, 20.0);
  }
}

// True to quit.
bool ViewerLoop::handle_key(SDL_Keycode key) {
  const double now = wall_clock();
  switch (key) {
    case SDLK_q:
    case SDLK_ESCAPE:
      return true;
    case SDLK_SPACE:
      clock_.toggle(now);
      if (clock_.playing()) drop_picture();
      break;
    case SDLK_RIGHT:
      clock_.step(1, now);
      break;
    case SDLK_LEFT:
      clock_.step(-1, now);
      break;
    case SDLK_HOME:
      clock_.seek(animation_->start(), now);
      break;
    case SDLK_END:
      clock_.seek(animation_->end(), now);
      break;
    case SDLK_PAGEUP:
    case SDLK_PAGEDOWN:
      seek_key(key);
      break;
    case SDLK_LEFTBRACKET:
      clock_.slower(now);
      break;
    case SDLK_RIGHTBRACKET:
      clock_.faster(now);
      break;
    case SDLK_l:
      clock_.set_loop(!clock_.loop(), now);
      break;
    case SDLK_t:
      trail_ = !trail_;
      break;
    case SDLK_c:
      orbit_view_ = !orbit_view_;
      break;
    case SDLK_s:
      save_view();
      break;
    case SDLK_h:
    case SDLK_F1:
      help_ = !help_;
      break;
    case SDLK_p:
      render_moment();
      break;
    case SDLK_v:
      if (picture_texture_) side_by_side_ = !side_by_side_;
      break;
    default:
      break;
  }
  return false;
}

// The previous key of any object strictly before the time (less half a frame, so a key
// just passed is not found again), or the next one after it.
void ViewerLoop::seek_key(SDL_Keycode key) {
  const double frame = 1 / animation_->timing().fps;
  const double t = clock_.time();
  double target = key == SDLK_PAGEUP ? animation_->start() : animation_->end();
  for (const double k : animation_->key_times()) {
    if (key == SDLK_PAGEUP && k < t - frame / 2) target = k;
    if (key == SDLK_PAGEDOWN && k > t + frame / 2) {
      target = k;
      break;
    }
  }
  clock_.seek(target, wall_clock());
}

bool ViewerLoop::on_timeline(int y) const {
  int w = 0, h = 0;
  SDL_GetWindowSize(window_.window(), &w, &h);
  return y >= h - static_cast<int>(kTimelineHeight);
}

// The time under x on the timeline, at the keys' marks as the overlay draws them.
void ViewerLoop::scrub(int x) {
  int w = 0, h = 0;
  SDL_GetWindowSize(window_.window(), &w, &h);
  const double margin = kTimelineMargin;
  const double u = std::clamp((x - margin) / std::max(1.0, w - 2 * margin), 0.0, 1.0);
  clock_.seek(animation_->start() + u * (animation_->end() - animation_->start()), wall_clock());
  time_changed();
}

}  // namespace keyframe::view
