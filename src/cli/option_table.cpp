// keyframe's options: each option's name, help, check and where its value goes.
#include "option_table.hpp"

#include <algorithm>
#include <cctype>
#include <cstdint>
#include <string>
#include <utility>

#include "option_checks.hpp"

namespace keyframe::cli {

GivenOptions OptionTable::given() const {
  GivenOptions given;
  given.framing = framing->count() > 0;
  given.camera_direction = direction->count() > 0;
  given.camera_smooth = smooth->count() > 0;
  given.tangents = tangents->count() > 0;
  given.shutter = shutter->count() > 0;
  given.gltf = gltf->count() > 0;
  given.gltf_mesh = gltf_mesh->count() > 0;
  given.gltf_bake = gltf_bake->count() > 0;
  given.screenshot = screenshot->count() > 0;
  given.at = at->count() > 0;
  given.at_frame = at_frame->count() > 0;
  given.background = background->count() > 0;
  given.camera_word = camera_word;
  return given;
}

namespace {

// --camera: a mode's word (any case, a near miss suggested), path:FILE, or chase:NAME
// and track:NAME (one object of a scene file, which load checks).
CLI::Validator camera_word_check(AnimationOptions& options) {
  return CLI::Validator(
      [&options](std::string& typed) -> std::string {
        std::string word = typed;
        std::transform(word.begin(), word.end(), word.begin(),
                       [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
        using keyframe::CameraMode;
        const std::pair<const char*, CameraMode> modes[] = {{"frame", CameraMode::frame},
                                                            {"chase", CameraMode::chase},
                                                            {"track", CameraMode::track},
                                                            {"fixed", CameraMode::fixed}};
        for (const auto& [name, mode] : modes) {
          if (word == name) {
            options.camera.mode = mode;
            return {};
          }
        }
        if (word.compare(0, 5, "path:") == 0) {
          if (typed.size() == 5) return "path: needs a file, e.g. path:camera.txt";
          options.camera.mode = CameraMode::path;
          options.camera_path = typed.substr(5);
          return {};
        }
        for (const auto& [name, mode] : {modes[1], modes[2]}) {
          const std::string prefix = std::string(name) + ":";
          if (word.compare(0, prefix.size(), prefix) != 0) continue;
          if (typed.size() == prefix.size()) {
            return prefix + " needs an object's name from the scene file, e.g. " + prefix + "ball";
          }
          options.camera.mode = mode;
          options.camera_object = typed.substr(prefix.size());
          return {};
        }
        std::string closest;
        for (const auto& [name, mode] : modes) {
          if (edit_distance(word, name) <= 2) closest = name;
        }
        return "'" + typed +
               "' is not one of frame, chase, track, fixed, path:FILE, chase:NAME, track:NAME" +
               (closest.empty() ? "" : "; did you mean '" + closest + "'?");
      },
      "");
}

// A file name that is not empty; `needs` says what it needs when it is.
CLI::Validator file_name_check(const std::string& needs) {
  return CLI::Validator(
      [needs](std::string& typed) -> std::string { return typed.empty() ? needs : ""; }, "");
}

// --screenshot: a name ending in .png (any case) before which there is a name.
CLI::Validator png_name_check() {
  return CLI::Validator(
      [](std::string& typed) -> std::string {
        std::string end = typed.size() >= 4 ? typed.substr(typed.size() - 4) : "";
        std::transform(end.begin(), end.end(), end.begin(),
                       [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
        return end == ".png" && typed.size() > 4
                   ? ""
                   : "needs a file name ending in .png (the picture is a PNG), got '" + typed + "'";
      },
      "");
}

// The input, the frames and the object: what every run needs.
void add_scene_options(CLI::App& app, AnimationOptions& options, OptionTable& table) {
  app.add_flag("--version", table.version, "Print the version and exit");
  app.add_option("INFILE", options.input_path, "Keyframe file, or - for standard input")
      ->type_name("")
      ->required();
  app.add_option("OUTPREFIX", options.output_prefix,
                 "Start of every frame file name, e.g. out/anim_ (directories are created); "
                 "without it (and without --gltf, --poses, --keys, --check) the animation "
                 "plays in a window")
      ->type_name("");
  app.add_option("--fps", options.fps, "Frames per second")
      ->type_name("N")
      ->capture_default_str()
      ->check(positive_up_to(1e6));
  app.add_option("--width", options.camera.width, "Image width in pixels (camera aspect)")
      ->type_name("W")
      ->capture_default_str()
      ->check(whole_number(1, 100000));
  app.add_option("--height", options.camera.height, "Image height in pixels (camera aspect)")
      ->type_name("H")
      ->capture_default_str()
      ->check(whole_number(1, 100000));
  app.add_option("--template", options.template_path,
                 "POV-Ray include file that declares KF_Object and the scenery; copied beside "
                 "the frames")
      ->type_name("FILE")
      ->capture_default_str();
  app.add_option("--object-radius", options.camera.object_radius,
                 "Radius of a sphere about the template's origin that holds its KF_Object: the "
                 "camera frames it (the default glider is scaled to fill it)")
      ->type_name("R")
      ->capture_default_str()
      ->check(positive_up_to(1e9));
  app.add_flag("--radians", table.radians, "theta is in radians (default: degrees)");
}

// The camera: its mode and how it frames and moves.
void add_camera_options(CLI::App& app, AnimationOptions& options, OptionTable& table) {
  app.add_option("--camera", table.camera_word,
                 "frame: travel with the object, framed from --camera-direction, smoothed "
                 "over the clip; chase: behind and above its direction of travel; track: "
                 "from one place, turning and zooming; fixed: the whole path from one "
                 "place; path:FILE: along your camera keys (t, x, y, z), looking at the "
                 "object. A scene's objects are framed together; chase:NAME and track:NAME "
                 "follow one of them alone")
      ->type_name("frame|chase|track|fixed|path:FILE|chase:NAME|track:NAME")
      ->capture_default_str()
      ->check(camera_word_check(options));
  table.framing = app.add_option("--framing", options.camera.framing,
                                 "Share of the image height the object's bounding sphere fills (a "
                                 "scene's objects: their "
                                 "spheres, together; of the "
                                 "width, for an image taller than wide); every mode but fixed")
                      ->type_name("F")
                      ->capture_default_str()
                      ->check(open_unit_interval());
  table.direction =
      app.add_option_function<std::string>(
             "--camera-direction",
             [&options](const std::string& text) {
               std::string error;
               if (!parse_direction(text, options.camera.direction, error)) {
                 throw CLI::ValidationError("--camera-direction", error);
               }
             },
             "Where the camera is seen from the object (frame) or the path's centre (track, "
             "fixed)")
          ->type_name("X,Y,Z")
          ->default_str("0.45,0.3,-1");
  table.smooth =
      app.add_option("--camera-smooth", options.camera.smooth_seconds,
                     "How calmly the camera moves (frame) or turns (chase): the smoothing's "
                     "standard deviation in seconds; 0 for none")
          ->type_name("SECONDS")
          ->capture_default_str()
          ->check(zero_up_to(1e6));
}

// The motion between the keys: path, orientation, timing and motion blur.
void add_motion_options(CLI::App& app, AnimationOptions& options, OptionTable& table) {
  add_choice(app, "--translation", options.interpolation.translation, translation_mode_words(),
             "Path through the keys: straight lines, or a Catmull-Rom spline (uniform, "
             "centripetal or chordal)");
  add_choice(app, "--rotation", options.interpolation.rotation, rotation_mode_words(),
             "Orientation between keys: shortest-arc slerp, or the smooth Shoemake Bezier or "
             "squad curves");
  app.add_flag("--spins", options.interpolation.spins,
               "Between keys about the same axis, turn by the angle as written (0 -> 720 is two "
               "turns), not the shortest way");
  app.add_option("--ease", options.ease_spec,
                 "Timing (t -> u): linear, ease, ease-in, ease-out, ease-in-out, "
                 "'cubic-bezier(x1,y1,x2,y2)' or table:FILE")
      ->type_name("SPEC")
      ->capture_default_str();
  add_choice(app, "--ease-scope", options.interpolation.ease_scope,
             {{"segment", EaseScope::segment}, {"whole", EaseScope::whole}},
             "segment: ease in and out of every key; whole: over the whole animation");
  table.tangents =
      add_choice(app, "--tangents", options.interpolation.tangents,
                 {{"keys", TangentMode::keys}, {"time", TangentMode::time}},
                 "keys: smooth curves smooth in u (velocity jumps at unevenly timed keys); time: "
                 "velocity and angular velocity continuous in time at every key");
  add_choice(app, "--speed", options.interpolation.speed,
             {{"keys", SpeedMode::keys}, {"constant", SpeedMode::constant}},
             "keys: at each key at its time; constant: along the path at constant speed");
  app.add_option("--motion-blur", options.blur.subframes,
                 "Motion blur: N sub-frame scenes a frame over the shutter, beside the "
                 "frame's own; make render averages their images in linear light (1: none)")
      ->type_name("N")
      ->capture_default_str()
      ->check(whole_number(1, kMaxSubframes));
  table.shutter =
      app.add_option("--shutter", options.blur.shutter,
                     "With --motion-blur, the share of the frame interval the shutter is open, "
                     "centred on the frame's time (0.5: a 180-degree shutter)")
          ->type_name("S")
          ->capture_default_str()
          ->check(share_up_to_one());
}

// What else a run writes beside the frames.
void add_file_options(CLI::App& app, AnimationOptions& options, OptionTable& table) {
  app.add_flag("--trail", options.trail,
               "Draw the path and the keys in every frame (one include beside the frames)");
  const CLI::Validator a_path = file_name_check("needs a file name (or - for standard output)");
  app.add_option("--poses", options.poses_path,
                 "Also write a CSV row a frame: time, position, orientation, camera, speed "
                 "(units/s) and angular speed (degrees/s); - for standard output")
      ->type_name("FILE.csv")
      ->check(a_path);
  app.add_option("--keys", options.keys_path,
                 "Also write a CSV row a key: its time, nearest frame, position and "
                 "orientation; - for standard output")
      ->type_name("FILE.csv")
      ->check(a_path);
  table.gltf =
      app.add_option("--gltf", options.gltf_path,
                     "Also write the whole animation, object and camera, as one glTF 2.0 asset "
                     "for 3D viewers and Blender: .glb (one file) or .gltf (with a .bin); "
                     "OUTPREFIX may then be left out")
          ->type_name("FILE.glb")
          ->check(file_name_check("needs a file name ending in .glb or .gltf"));
  table.gltf_mesh =
      app.add_option("--gltf-mesh", options.gltf_mesh_path,
                     "The object's model in the --gltf asset, a .glb or .gltf (default: the "
                     "template's glider)")
          ->type_name("FILE.glb")
          ->check(CLI::Validator(CLI::ExistingFile).description(""));
  table.gltf_bake = app.add_flag(
      "--gltf-bake", options.gltf_bake,
      "In the --gltf asset, every channel one key a frame, also where glTF could hold the "
      "curve itself: for importers that interpolate otherwise (Blender 3.4)");
}

// The window and its screenshot.
void add_window_options(CLI::App& app, AnimationOptions& options, OptionTable& table) {
  table.screenshot =
      app.add_option("--screenshot", options.screenshot_path,
                     "With no OUTPREFIX: draw the viewer's view at --at (or --at-frame) into "
                     "this PNG, off-screen, and exit (no window, no display needed)")
          ->type_name("FILE.png")
          ->check(png_name_check());
  table.at = app.add_option("--at", options.at_time,
                            "The time shown, in seconds: the --screenshot's, or where the window "
                            "starts, paused (default: the first frame)")
                 ->type_name("T");
  table.at_frame =
      app.add_option("--at-frame", options.at_frame, "The same as --at, as a frame number")
          ->type_name("N")
          ->check(whole_number(std::uint64_t{0}, std::uint64_t{1} << 53));
  table.background =
      add_choice(app, "--background", options.transparent_background,
                 {{"scene", false}, {"transparent", true}},
                 "scene: the ground and the sky; transparent (with --screenshot): the object "
                 "alone on alpha 0, a matte for compositing");
}

// How a run checks and reports.
void add_run_options(CLI::App& app, AnimationOptions& options) {
  app.add_flag("--check", options.check,
               "Check the keyframe file, the options and the template; write nothing");
  app.add_flag("--quiet", options.quiet, "Print no warnings");
  app.add_flag("--werror", options.werror, "Treat warnings as errors (exit status 1)");
  app.add_option("--max-frames", options.max_frames, "Refuse animations with more frames than this")
      ->type_name("N")
      ->capture_default_str()
      ->check(whole_number(std::uint64_t{1}, std::uint64_t{1} << 53));
}

}  // namespace

void add_options(CLI::App& app, AnimationOptions& options, OptionTable& table) {
  // In this order in --help.
  add_scene_options(app, options, table);
  add_camera_options(app, options, table);
  add_motion_options(app, options, table);
  add_file_options(app, options, table);
  add_window_options(app, options, table);
  add_run_options(app, options);
}

}  // namespace keyframe::cli
