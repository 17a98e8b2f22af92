// view_bench KEYFRAME_SOURCE_DIR WORK_DIR: the viewer's two figures (docs/benchmarks.md,
// make bench), each beside a baseline from the same run:
//   1. frames a second drawn at 1280x720 (the live view of examples/fly-by.key with
//      its trail, 4x multisampled, on whatever GL the offscreen driver gives: Mesa's
//      llvmpipe here), beside the same at 320x240;
//   2. the time from a save (a 10,000-key file renamed over the watched one) to the
//      reloaded picture drawn at 1280x720: the watcher's settling, the load, the
//      upload and one frame; beside it the load alone (what keyframe --check does).
// Drawing ends with glFinish, so each frame is counted when it is drawn, not queued.
#include <epoxy/gl.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <random>
#include <sstream>
#include <string>
#include <vector>

#include "gl_renderer.hpp"
#include "gl_window.hpp"
#include "keyframe/load/planned_animation.hpp"
#include "keyframe/view/file_watcher.hpp"
#include "view_requests.hpp"
#include "viewer_session.hpp"

namespace {

using namespace keyframe;
using namespace keyframe::view;

double now() {
  return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}

double frames_per_second(Renderer& renderer, ViewedAnimation& animation, int width, int height) {
  const double seconds = 3;
  int frames = 0;
  const double start = now();
  double t = animation.start();
  while (now() - start < seconds) {
    renderer.draw_offscreen(animation_request(animation, t, 16.0 / 9, true), width, height);
    glFinish();
    ++frames;
    t += 1.0 / 60;
    if (t > animation.end()) t = animation.start();
  }
  return frames / (now() - start);
}

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  return v[v.size() / 2];
}

}  // namespace

int main(int argc, char** argv) {
  if (argc != 3) {
    std::cerr << "usage: view_bench KEYFRAME_SOURCE_DIR WORK_DIR\n";
    return 2;
  }
  const std::string source = argv[1], work = argv[2];
  AnimationOptions options;
  options.template_path = source + "/templates/default.inc";
  options.input_path = source + "/examples/fly-by.key";
  options.trail = true;
  options.camera.width = 1280;
  options.camera.height = 720;
  std::ostringstream messages;
  Loaded loaded = load_viewed(options, messages);
  if (!loaded.animation) {
    std::cerr << messages.str();
    return 1;
  }
  GlWindow window("view_bench", 16, 16, /*offscreen=*/true);
  Renderer renderer;
  renderer.set_animation(*loaded.animation);
  std::printf("  GL: %s\n", reinterpret_cast<const char*>(glGetString(GL_RENDERER)));
  const double big = frames_per_second(renderer, *loaded.animation, 1280, 720);
  const double small = frames_per_second(renderer, *loaded.animation, 320, 240);
  std::printf(
      "  1280x720: %.1f frames/s (%.2f of 60 Hz); 320x240: %.1f frames/s; 1280x720 / 320x240 = "
      "%.2f\n",
      big, big / 60, small, big / small);

  // 10,000 keys a tenth of a second apart, random positions and rotations.
  std::mt19937 random(5);
  std::uniform_real_distribution<double> coordinate(-50, 50), angle(-180, 180);
  std::string text;
  for (int i = 0; i < 10000; ++i) {
    char line[160];
    std::snprintf(line, sizeof line, "%.1f, %.3f, %.3f, %.3f, %.3f, %.3f, %.3f, %.2f\n", i * 0.1,
                  coordinate(random), coordinate(random), coordinate(random), coordinate(random),
                  coordinate(random), coordinate(random), angle(random));
    text += line;
  }
  std::filesystem::create_directories(work);
  const std::string keys = work + "/many.key", staged = work + "/many.key.new";
  std::ofstream(keys) << "0, 0,0,0, 0,1,0, 0\n1, 1,0,0, 0,1,0, 0\n";
  options.input_path = keys;
  options.trail = false;
  std::vector<double> total, settle, load, draw, load_alone;
  for (int run = 0; run < 5; ++run) {
    FileWatcher watcher({keys}, now());
    std::ofstream(staged) << text << (run % 2 ? "" : "\n");
    const double saved = now();
    std::filesystem::rename(staged, keys);
    while (!watcher.poll(now())) watcher.wait(now(), 0.05);
    const double seen = now();
    std::ostringstream ignored;
    Loaded reloaded = load_viewed(options, ignored);
    const double loaded_at = now();
    if (!reloaded.animation) {
      std::cerr << ignored.str();
      return 1;
    }
    renderer.set_animation(*reloaded.animation);
    renderer.draw_offscreen(animation_request(*reloaded.animation, 500, 16.0 / 9, false), 1280,
                            720);
    glFinish();
    const double drawn = now();
    total.push_back(drawn - saved);
    settle.push_back(seen - saved);
    load.push_back(loaded_at - seen);
    draw.push_back(drawn - loaded_at);
    const double alone = now();
    load_animation(options, ignored);
    load_alone.push_back(now() - alone);
  }
  std::printf(
      "  save to reloaded picture, 10,000 keys (1000 s, 30,000 frames), median of 5: %.0f ms\n"
      "    (the watcher's settling %.0f ms, the load %.0f ms, the upload and a frame %.0f ms);\n"
      "    the load alone (keyframe --check's): %.0f ms; save-to-picture / load alone = %.2f\n",
      median(total) * 1e3, median(settle) * 1e3, median(load) * 1e3, median(draw) * 1e3,
      median(load_alone) * 1e3, median(total) / median(load_alone));
  return 0;
}
