// The viewer's window (viewer_window.hpp): one loop that waits on events when nothing
// moves, draws at the display's rate when playing, and reloads when a file settles.
#include "viewer_window.hpp"

#include <SDL.h>
#include <epoxy/gl.h>
#include <imgui.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <optional>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include "backends/imgui_impl_opengl3.h"
#include "backends/imgui_impl_sdl.h"
#include "gl_leak_scope.hpp"
#include "gl_renderer.hpp"
#include "gl_window.hpp"
#include "keyframe/base/number_format.hpp"
#include "keyframe/view/file_watcher.hpp"
#include "keyframe/view/playback_clock.hpp"
#include "png_image.hpp"
#include "povray_snapshot.hpp"
#include "view_requests.hpp"
#include "viewer_session.hpp"

namespace keyframe::view {

namespace {

double wall_clock() {
  using namespace std::chrono;
  return duration<double>(steady_clock::now().time_since_epoch()).count();
}

PlaybackRange range_of(const ViewedAnimation& animation) {
  return {animation.start(), animation.end(), animation.timing().fps};
}

// A number for the overlay: a few significant digits, not a scene's ten decimals.
std::string short_number(double v, int digits = 4) {
  char text[64];
  std::snprintf(text, sizeof text, "%.*g", digits, v);
  return text;
}

constexpr const char* kHelp =
    "Space      play, pause\n"
    "Left Right a frame back, on\n"
    "PgUp PgDn  previous, next key\n"
    "Home End   first, last frame\n"
    "[ ]        half, double rate\n"
    "L  loop    T  trail\n"
    "C  orbit camera (drag, wheel)\n"
    "P  POV-Ray this moment\n"
    "V  beside the live view\n"
    "S  save the view (PNG)\n"
    "H  help    Q  quit\n"
    "Drag the timeline to scrub.";

// The watcher's thread: sleeps in FileWatcher::wait and posts an event to the window's
// loop whenever a watched file has changed and settled.
class WatchThread {
 public:
  WatchThread(const std::vector<std::string>& files, Uint32 event_type)
      : watcher_(files, wall_clock(), settings()), event_type_(event_type) {
    thread_ = std::thread([this] { run(); });
  }
  ~WatchThread() {
    stop_ = true;
    thread_.join();
  }

 private:
  static WatchSettings settings() {
    WatchSettings s;
    const char* mode = std::getenv("KF_WATCH");
    s.force_polling = mode && std::string(mode) == "poll";
    return s;
  }
  void run() {
    while (!stop_) {
      watcher_.wait(wall_clock(), 0.1);
      if (watcher_.poll(wall_clock())) {
        SDL_Event event{};
        event.type = event_type_;
        SDL_PushEvent(&event);
      }
    }
  }
  FileWatcher watcher_;
  Uint32 event_type_;
  std::atomic<bool> stop_{false};
  std::thread thread_;
};

class Viewer {
 public:
  Viewer(const AnimationOptions& options, std::unique_ptr<ViewedAnimation> animation, double start,
         GlWindow& window)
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

  int run(Uint32 reload_event) {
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

 private:
  double refresh_rate() const {
    SDL_DisplayMode mode;
    const int display = SDL_GetWindowDisplayIndex(window_.window());
    if (display >= 0 && SDL_GetCurrentDisplayMode(display, &mode) == 0 && mode.refresh_rate > 0) {
      return std::min(mode.refresh_rate, 240);
    }
    return 60;
  }

  void set_title() {
    SDL_SetWindowTitle(window_.window(), ("keyframe: " + describe(*animation_)).c_str());
  }

  // Every moment but the one POV-Ray rendered hides its picture.
  void time_changed() {
    if (picture_texture_ && std::abs(clock_.time() - picture_time_) > 1e-12) drop_picture();
  }
  void drop_picture() {
    if (picture_texture_) renderer_.delete_texture(picture_texture_);
    picture_texture_ = 0;
    side_by_side_ = false;
  }

  void reload() {
    std::ostringstream messages;
    Loaded loaded = load_viewed(options_, messages);
    if (!loaded.animation) {
      std::string text = messages.str();
      if (text.empty()) text = "keyframe: error: the animation did not load\n";
      // The first line on standard error; the first few in the banner.
      std::cerr << text.substr(0, text.find('\n') + 1) << std::flush;
      banner_.clear();
      std::istringstream lines(text);
      std::string line;
      for (int n = 0; n < 6 && std::getline(lines, line); ++n) banner_ += line + "\n";
      return;
    }
    animation_ = std::move(loaded.animation);
    renderer_.set_animation(*animation_);
    clock_.set_range(range_of(*animation_), wall_clock());
    banner_.clear();
    drop_picture();
    snapshot_.cancel();
    set_title();
    // One line a reload, with the file's first warning if it has any.
    std::string warnings = messages.str();
    std::size_t more = 0;
    for (std::size_t at = 0; (at = warnings.find('\n', at)) != std::string::npos; ++at) ++more;
    const std::string first = warnings.substr(0, warnings.find('\n'));
    std::cerr << "keyframe: reloaded " << describe(*animation_);
    if (!first.empty()) {
      std::cerr << "; " << first;
      if (more > 1) std::cerr << " (and " << more - 1 << " more)";
    }
    std::cerr << '\n' << std::flush;
  }

  // A key or the mouse; true to quit.
  bool handle(const SDL_Event& event) {
    const double now = wall_clock();
    if (event.type == SDL_QUIT) return true;
    if (event.type == SDL_WINDOWEVENT && event.window.event == SDL_WINDOWEVENT_CLOSE) return true;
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
    if (event.type != SDL_KEYDOWN) return false;
    const SDL_Keycode key = event.key.keysym.sym;
    const double frame = 1 / animation_->timing().fps;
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
      case SDLK_PAGEDOWN: {
        // The previous key strictly before the time (less half a frame, so a key just
        // passed is not found again), or the next one after it.
        const double t = clock_.time();
        double target = key == SDLK_PAGEUP ? animation_->start() : animation_->end();
        for (std::size_t i = 0; i < animation_->key_count(); ++i) {
          const double k = animation_->key_time(i);
          if (key == SDLK_PAGEUP && k < t - frame / 2) target = k;
          if (key == SDLK_PAGEDOWN && k > t + frame / 2) {
            target = k;
            break;
          }
        }
        clock_.seek(target, now);
        break;
      }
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
    time_changed();
    return false;
  }

  // The timeline: a strip along the bottom of the window.
  static constexpr float kTimelineHeight = 34;
  bool on_timeline(int y) const {
    int w = 0, h = 0;
    SDL_GetWindowSize(window_.window(), &w, &h);
    return y >= h - static_cast<int>(kTimelineHeight);
  }
  void scrub(int x) {
    int w = 0, h = 0;
    SDL_GetWindowSize(window_.window(), &w, &h);
    const double margin = 12;
    const double u = std::clamp((x - margin) / std::max(1.0, w - 2 * margin), 0.0, 1.0);
    clock_.seek(animation_->start() + u * (animation_->end() - animation_->start()), wall_clock());
    time_changed();
  }

  DrawRequest request(double aspect) {
    const double t = clock_.time();
    return orbit_view_ ? orbit_request(*animation_, t, aspect, orbit_)
                       : animation_request(*animation_, t, aspect, trail_);
  }

  // S: the 3D view alone, at the window's size, as a new file here.
  void save_view() {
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
  void render_moment() {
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

  void take_snapshot() {
    const PovraySnapshot::State state = snapshot_.poll();
    if (state == PovraySnapshot::State::done) {
      const double t = snapshot_.time();
      RgbaImage picture = snapshot_.take_picture();
      if (std::abs(t - clock_.time()) <= 1e-12) {
        picture_texture_ = renderer_.make_texture(picture.pixels, picture.width, picture.height);
        picture_time_ = t;
        std::cout << "keyframe: POV-Ray's frame of " << short_number(t, 6) << " s, "
                  << picture.width << "x" << picture.height << ", in "
                  << short_number(wall_clock() - render_start_, 3) << " s\n"
                  << std::flush;
      }
    } else if (state == PovraySnapshot::State::failed) {
      std::cerr << "keyframe: error: " << snapshot_.error() << '\n' << std::flush;
      snapshot_.cancel();
    }
  }

  void draw() {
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

  void draw_overlay() {
    ImGui_ImplOpenGL3_NewFrame();
    ImGui_ImplSDL2_NewFrame();
    ImGui::NewFrame();
    const ImGuiIO& io = ImGui::GetIO();
    const float width = io.DisplaySize.x, height = io.DisplaySize.y;
    const double t = clock_.time();
    ViewedAnimation& a = *animation_;

    ImGui::SetNextWindowPos(ImVec2(8, 8));
    ImGui::SetNextWindowBgAlpha(0.55f);
    ImGui::Begin("##status", nullptr,
                 ImGuiWindowFlags_NoDecoration | ImGuiWindowFlags_AlwaysAutoResize |
                     ImGuiWindowFlags_NoInputs | ImGuiWindowFlags_NoFocusOnAppearing |
                     ImGuiWindowFlags_NoNav);
    const std::size_t segment = a.segment(t);
    const MotionRates rates = a.rates(t);
    ImGui::Text("t %s / %s s   frame %llu / %llu", short_number(t, 6).c_str(),
                short_number(a.end(), 6).c_str(), static_cast<unsigned long long>(clock_.frame()),
                static_cast<unsigned long long>(clock_.frame_count()));
    if (a.key_count() > 1) {
      ImGui::Text("key %zu to %zu   speed %s units/s", segment, segment + 1,
                  short_number(rates.speed).c_str());
    } else {
      ImGui::Text("one key   speed 0 units/s");
    }
    ImGui::Text("%s x%s%s%s%s", clock_.playing() ? "playing" : "paused",
                short_number(clock_.rate(), 3).c_str(), clock_.loop() ? "  loop" : "",
                trail_ ? "  trail" : "", orbit_view_ ? "  orbit camera" : "  animation camera");
    if (snapshot_.poll() == PovraySnapshot::State::rendering) {
      ImGui::Text("POV-Ray: rendering %d%%", static_cast<int>(snapshot_.progress() * 100));
    } else if (picture_texture_) {
      ImGui::Text(side_by_side_ ? "live view | POV-Ray's frame (V)"
                                : "POV-Ray's frame (V: beside the live view)");
    }
    ImGui::TextDisabled("H: keys");
    ImGui::End();

    if (!banner_.empty()) {
      ImGui::SetNextWindowPos(ImVec2(width / 2, 8), ImGuiCond_Always, ImVec2(0.5f, 0));
      ImGui::SetNextWindowBgAlpha(0.85f);
      ImGui::PushStyleColor(ImGuiCol_WindowBg, IM_COL32(120, 20, 20, 230));
      ImGui::Begin("##banner", nullptr,
                   ImGuiWindowFlags_NoDecoration | ImGuiWindowFlags_AlwaysAutoResize |
                       ImGuiWindowFlags_NoInputs | ImGuiWindowFlags_NoNav);
      ImGui::TextUnformatted(banner_.c_str());
      ImGui::TextUnformatted("(the last good animation plays on; save the file again to reload)");
      ImGui::End();
      ImGui::PopStyleColor();
    }

    if (help_) {
      // Bottom right, above the timeline: the object is at the centre.
      ImGui::SetNextWindowPos(ImVec2(width - 8, height - kTimelineHeight - 8), ImGuiCond_Always,
                              ImVec2(1, 1));
      ImGui::SetNextWindowBgAlpha(0.75f);
      ImGui::Begin("Keys", nullptr,
                   ImGuiWindowFlags_AlwaysAutoResize | ImGuiWindowFlags_NoInputs |
                       ImGuiWindowFlags_NoCollapse | ImGuiWindowFlags_NoNav);
      ImGui::TextUnformatted(kHelp);
      ImGui::End();
    }

    // The timeline: every key a mark, the time a handle.
    ImDrawList* draw = ImGui::GetForegroundDrawList();
    const float top = height - kTimelineHeight, margin = 12;
    draw->AddRectFilled(ImVec2(0, top), ImVec2(width, height), IM_COL32(20, 24, 32, 200));
    const float x0 = margin, x1 = width - margin, mid = top + kTimelineHeight / 2;
    draw->AddLine(ImVec2(x0, mid), ImVec2(x1, mid), IM_COL32(160, 170, 190, 255), 2);
    const double span = std::max(a.end() - a.start(), 1e-12);
    const auto x_of = [&](double time) {
      return x0 + static_cast<float>((time - a.start()) / span) * (x1 - x0);
    };
    for (std::size_t i = 0; i < a.key_count(); ++i) {
      const float x = x_of(a.key_time(i));
      draw->AddLine(ImVec2(x, mid - 8), ImVec2(x, mid + 8), IM_COL32(242, 31, 191, 255), 2);
    }
    const float now_x = x_of(t);
    draw->AddTriangleFilled(ImVec2(now_x - 6, top + 2), ImVec2(now_x + 6, top + 2),
                            ImVec2(now_x, mid), IM_COL32(255, 200, 40, 255));
    draw->AddLine(ImVec2(now_x, top + 2), ImVec2(now_x, height - 2), IM_COL32(255, 200, 40, 255),
                  2);

    ImGui::Render();
    glViewport(0, 0, static_cast<int>(io.DisplaySize.x * io.DisplayFramebufferScale.x),
               static_cast<int>(io.DisplaySize.y * io.DisplayFramebufferScale.y));
    ImGui_ImplOpenGL3_RenderDrawData(ImGui::GetDrawData());
  }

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

}  // namespace

int run_window(const AnimationOptions& options, std::unique_ptr<ViewedAnimation> animation,
               double start, std::ostream& messages) {
  std::unique_ptr<GlWindow> window;
  try {
    window = std::make_unique<GlWindow>("keyframe: " + describe(*animation), options.camera.width,
                                        options.camera.height, /*offscreen=*/false);
  } catch (const WindowError& e) {
    messages << "keyframe: error: cannot open a window (" << e.what()
             << "): give OUTPREFIX to write POV-Ray scenes, or --gltf FILE.glb\n";
    return kExitInputError;
  }
  IMGUI_CHECKVERSION();
  std::optional<GlLeakScope> gl_calls(std::in_place);
  ImGui::CreateContext();
  ImGui::GetIO().IniFilename = nullptr;  // no imgui.ini left in the user's folder
  ImGui::StyleColorsDark();
  ImGui_ImplSDL2_InitForOpenGL(window->window(), window->context());
  ImGui_ImplOpenGL3_Init("#version 330 core");
  gl_calls.reset();
  int status = kExitSuccess;
  {
    const Uint32 reload_event = SDL_RegisterEvents(1);
    Viewer viewer(options, std::move(animation), start, *window);
    WatchThread watch(watched_files(options), reload_event);
    status = viewer.run(reload_event);
  }
  gl_calls.emplace();
  ImGui_ImplOpenGL3_Shutdown();
  ImGui_ImplSDL2_Shutdown();
  ImGui::DestroyContext();
  return status;
}

}  // namespace keyframe::view
