// The viewer's window (viewer_window.hpp): the window, Dear ImGui's context about it,
// the file watcher's thread and the loop (viewer_loop.hpp) between them.
#include "viewer_window.hpp"

#include <SDL.h>
#include <imgui.h>

#include <atomic>
#include <cstdlib>
#include <optional>
#include <ostream>
#include <string>
#include <thread>
#include <vector>

#include "backends/imgui_impl_opengl3.h"
#include "backends/imgui_impl_sdl.h"
#include "gl_leak_scope.hpp"
#include "gl_window.hpp"
#include "keyframe/view/file_watcher.hpp"
#include "viewer_loop.hpp"
#include "viewer_session.hpp"

namespace keyframe::view {

namespace {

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
    const std::vector<std::string> watched = animation->watched_files();
    ViewerLoop viewer(options, std::move(animation), start, *window);
    WatchThread watch(watched, reload_event);
    status = viewer.run(reload_event);
  }
  gl_calls.emplace();
  ImGui_ImplOpenGL3_Shutdown();
  ImGui_ImplSDL2_Shutdown();
  ImGui::DestroyContext();
  return status;
}

}  // namespace keyframe::view
