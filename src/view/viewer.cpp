// The viewer's entry: load, then one off-screen picture (--screenshot) or the window.
#include "keyframe/view/viewer.hpp"

#include <filesystem>
#include <ostream>

#include "gl_renderer.hpp"
#include "gl_window.hpp"
#include "keyframe/load/run_error.hpp"
#include "png_image.hpp"
#include "view_requests.hpp"
#include "viewer_session.hpp"
#include "viewer_window.hpp"

namespace keyframe::view {

namespace {

// --screenshot: the view at the requested time at --width x --height, as POV-Ray's
// frame of that time would show it, with nothing on screen.
int take_screenshot(const AnimationOptions& options, ViewedAnimation& animation, double t,
                    std::ostream& messages) {
  try {
    GlWindow window("keyframe", 16, 16, /*offscreen=*/true);
    Renderer renderer;
    renderer.set_animation(animation);
    const int width = options.camera.width, height = options.camera.height;
    DrawRequest request =
        animation_request(animation, t, animation.plan().scene.aspect, options.trail);
    request.transparent = options.transparent_background;
    RgbaImage image;
    image.width = width;
    image.height = height;
    image.pixels = renderer.draw_to_pixels(request, width, height);
    // Missing folders are made, as for OUTPREFIX.
    const std::filesystem::path folder =
        std::filesystem::path(options.screenshot_path).parent_path();
    if (!folder.empty()) std::filesystem::create_directories(folder);
    write_png(options.screenshot_path, image);
  } catch (const WindowError& e) {
    messages << "keyframe: error: cannot draw off-screen (" << e.what()
             << "): give OUTPREFIX to write POV-Ray scenes, or --gltf FILE.glb\n";
    return kExitInputError;
  } catch (const std::filesystem::filesystem_error& e) {
    messages << "keyframe: error: cannot make the folder of " << options.screenshot_path << ": "
             << e.code().message() << '\n';
    return kExitInputError;
  } catch (...) {
    return report_error(messages);
  }
  return kExitSuccess;
}

}  // namespace

int run_viewer(const AnimationOptions& options, std::ostream& messages) {
  Loaded loaded = load_viewed(options, messages);
  if (!loaded.animation) return loaded.status;
  const std::optional<double> t = requested_time(options, *loaded.animation, messages);
  if (!t) return kExitUsageError;
  if (!options.screenshot_path.empty()) {
    return take_screenshot(options, *loaded.animation, *t, messages);
  }
  return run_window(options, std::move(loaded.animation), *t, messages);
}

}  // namespace keyframe::view
