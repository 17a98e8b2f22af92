// Command line: options -> AnimationOptions -> run_animation().

#include <unistd.h>

#include <CLI/CLI.hpp>
#include <algorithm>
#include <cctype>
#include <cmath>
#include <filesystem>
#include <iostream>
#include <vector>

#include "keyframe/animation.hpp"
#include "keyframe/number_format.hpp"

namespace {

using keyframe::AnimationOptions;

constexpr const char* kUsageLine =
    "usage: keyframe [options] INFILE OUTPREFIX, or keyframe --gltf FILE.glb [options] INFILE "
    "('keyframe --help' lists the options)\n";

// The default template: installed beside the binary (PREFIX/bin/keyframe ->
// PREFIX/share/keyframe/templates), else the source tree's, for a build tree.
std::string default_template_path() {
  namespace fs = std::filesystem;
  std::error_code error;
  const fs::path exe = fs::read_symlink("/proc/self/exe", error);
  if (!error) {
    const fs::path installed =
        exe.parent_path().parent_path() / "share" / "keyframe" / "templates" / "default.inc";
    if (fs::exists(installed, error)) return installed.string();
  }
  return KEYFRAME_SOURCE_TEMPLATE_DIR "/default.inc";
}

// A number option's check: `accepts` decides, `expected` says what it wants. CLI11's
// own number checks let "nan" through (every comparison with NaN is false): each
// `accepts` below is written so that NaN fails.
template <typename Accepts>
CLI::Validator number_in(Accepts accepts, const std::string& expected) {
  return CLI::Validator(
      [accepts, expected](std::string& text) -> std::string {
        double value = 0;
        if (!CLI::detail::lexical_cast(text, value) || !accepts(value)) {
          return "expected " + expected + ", got '" + text + "'";
        }
        return {};
      },
      "");
}

// The upper bounds keep every product downstream finite: with times and
// coordinates within 1e9 (validate.cpp), frame counts stay below 2e15 and camera
// distances below 1e19.
CLI::Validator positive_up_to(double highest) {
  return number_in([highest](double v) { return v > 0 && v <= highest; },
                   "a number greater than 0 and at most " + keyframe::format_number(highest));
}

CLI::Validator open_unit_interval() {
  return number_in([](double v) { return v > 0 && v < 1; },
                   "a number greater than 0 and less than 1");
}

// (0, 1]: --shutter, a share of the frame interval that may be all of it.
CLI::Validator share_up_to_one() {
  return number_in([](double v) { return v > 0 && v <= 1; },
                   "a number greater than 0 and at most 1");
}

CLI::Validator zero_up_to(double highest) {
  return number_in([highest](double v) { return v >= 0 && v <= highest; },
                   "a number from 0 to " + keyframe::format_number(highest));
}

// "X,Y,Z" (spaces allowed): three finite numbers, not all zero.
bool parse_direction(const std::string& text, keyframe::Vec3& out, std::string& error) {
  std::vector<double> values;
  std::size_t start = 0;
  while (start <= text.size()) {
    const std::size_t comma = std::min(text.find(',', start), text.size());
    std::string field = text.substr(start, comma - start);
    field.erase(0, field.find_first_not_of(" \t"));
    field.erase(field.find_last_not_of(" \t") + 1);
    double value = 0;
    if (!CLI::detail::lexical_cast(field, value) || !std::isfinite(value) ||
        std::fabs(value) > 1e9) {
      error = "expected three numbers X,Y,Z, got '" + text + "'";
      return false;
    }
    values.push_back(value);
    start = comma + 1;
  }
  if (values.size() != 3) {
    error = "expected three numbers X,Y,Z, got '" + text + "'";
    return false;
  }
  out = {values[0], values[1], values[2]};
  if (out.x == 0 && out.y == 0 && out.z == 0) {
    error =
        "the direction 0,0,0 points nowhere: give where the camera is seen from the object, "
        "e.g. 0.45,0.3,-1";
    return false;
  }
  return true;
}

template <typename Whole>
CLI::Validator whole_number(Whole lo, Whole hi) {
  return CLI::Validator(
      [lo, hi](std::string& text) -> std::string {
        Whole value = 0;
        if (!CLI::detail::lexical_cast(text, value) || value < lo || value > hi) {
          return "expected a whole number from " + std::to_string(lo) + " to " +
                 std::to_string(hi) + ", got '" + text + "'";
        }
        return {};
      },
      "");
}

// An option that takes one of a few words (any case) and sets an enum.
template <typename Enum>
CLI::Option* add_choice(CLI::App& app, const std::string& name, Enum& target,
                        const std::vector<std::pair<std::string, Enum>>& choices,
                        const std::string& description) {
  std::vector<std::string> words;
  std::string names, current;
  for (const auto& [word, value] : choices) {
    words.push_back(word);
    names += (names.empty() ? "" : "|") + word;
    if (value == target) current = word;
  }
  return app
      .add_option_function<std::string>(
          name,
          [&target, choices](const std::string& typed) {
            std::string word = typed;
            std::transform(word.begin(), word.end(), word.begin(),
                           [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
            for (const auto& [choice, value] : choices) {
              if (choice == word) target = value;
            }
          },
          description)
      ->type_name(names)
      ->default_str(current)
      ->check(CLI::IsMember(words, CLI::ignore_case).description(""));
}

std::size_t edit_distance(const std::string& a, const std::string& b) {
  std::vector<std::size_t> row(b.size() + 1);
  for (std::size_t j = 0; j <= b.size(); ++j) row[j] = j;
  for (std::size_t i = 1; i <= a.size(); ++i) {
    std::size_t diagonal = row[0];
    row[0] = i;
    for (std::size_t j = 1; j <= b.size(); ++j) {
      const std::size_t above = row[j];
      row[j] = std::min({row[j] + 1, row[j - 1] + 1, diagonal + (a[i - 1] != b[j - 1])});
      diagonal = above;
    }
  }
  return row[b.size()];
}

// For "unknown option '--fsp'": the closest real option, when it is close.
std::string suggestion(const CLI::App& app, const std::string& unknown) {
  const std::string name = unknown.substr(0, unknown.find('='));
  std::string best;
  std::size_t best_distance = 3;  // more edits than this is not a typo
  for (const CLI::Option* option : app.get_options()) {
    for (const std::string& long_name : option->get_lnames()) {
      const std::size_t d = edit_distance(name, "--" + long_name);
      if (d < best_distance) {
        best_distance = d;
        best = "--" + long_name;
      }
    }
  }
  return best.empty() ? std::string() : "; did you mean '" + best + "'?";
}

}  // namespace

int main(int argc, char** argv) {
  AnimationOptions options;
  options.template_path = default_template_path();
  bool radians = false;

  CLI::App app{
      "keyframe: animates one object from a keyframe file and writes one POV-Ray scene per "
      "frame.\nEach line of INFILE is a key: t, x, y, z, xa, ya, za, theta (seconds, position, "
      "rotation axis, angle).\nFrames are written as OUTPREFIX0000.pov, OUTPREFIX0001.pov, ...; "
      "render them with povray.",
      "keyframe"};
  bool version = false;
  app.add_flag("--version", version, "Print the version and exit");
  app.add_option("INFILE", options.input_path, "Keyframe file, or - for standard input")
      ->type_name("")
      ->required();
  app.add_option("OUTPREFIX", options.output_prefix,
                 "Start of every frame file name, e.g. out/anim_ (directories are created)")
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
  app.add_flag("--radians", radians, "theta is in radians (default: degrees)");
  std::string camera_word = "frame";
  CLI::Option* camera_option =
      app.add_option("--camera", camera_word,
                     "frame: travel with the object, framed from --camera-direction, smoothed "
                     "over the clip; chase: behind and above its direction of travel; track: "
                     "from one place, turning and zooming; fixed: the whole path from one "
                     "place; path:FILE: along your camera keys (t, x, y, z), looking at the "
                     "object")
          ->type_name("frame|chase|track|fixed|path:FILE")
          ->capture_default_str()
          ->check(CLI::Validator(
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
                std::string closest;
                for (const auto& [name, mode] : modes) {
                  if (edit_distance(word, name) <= 2) closest = name;
                }
                return "'" + typed + "' is not one of frame, chase, track, fixed, path:FILE" +
                       (closest.empty() ? "" : "; did you mean '" + closest + "'?");
              },
              ""));
  CLI::Option* framing_option =
      app.add_option("--framing", options.camera.framing,
                     "Share of the image height the object's bounding sphere fills (of the "
                     "width, for an image taller than wide); every mode but fixed")
          ->type_name("F")
          ->capture_default_str()
          ->check(open_unit_interval());
  CLI::Option* direction_option =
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
  CLI::Option* smooth_option =
      app.add_option("--camera-smooth", options.camera.smooth_seconds,
                     "How calmly the camera moves (frame) or turns (chase): the smoothing's "
                     "standard deviation in seconds; 0 for none")
          ->type_name("SECONDS")
          ->capture_default_str()
          ->check(zero_up_to(1e6));
  add_choice(app, "--translation", options.interpolation.translation,
             {{"linear", keyframe::TranslationMode::linear},
              {"catmull-rom", keyframe::TranslationMode::catmull_rom},
              {"centripetal", keyframe::TranslationMode::centripetal},
              {"chordal", keyframe::TranslationMode::chordal}},
             "Path through the keys: straight lines, or a Catmull-Rom spline (uniform, "
             "centripetal or chordal)");
  add_choice(app, "--rotation", options.interpolation.rotation,
             {{"slerp", keyframe::RotationMode::slerp},
              {"bezier", keyframe::RotationMode::bezier},
              {"squad", keyframe::RotationMode::squad}},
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
             {{"segment", keyframe::EaseScope::segment}, {"whole", keyframe::EaseScope::whole}},
             "segment: ease in and out of every key; whole: over the whole animation");
  CLI::Option* tangents_option =
      add_choice(app, "--tangents", options.interpolation.tangents,
                 {{"keys", keyframe::TangentMode::keys}, {"time", keyframe::TangentMode::time}},
                 "keys: smooth curves smooth in u (velocity jumps at unevenly timed keys); time: "
                 "velocity and angular velocity continuous in time at every key");
  add_choice(app, "--speed", options.interpolation.speed,
             {{"keys", keyframe::SpeedMode::keys}, {"constant", keyframe::SpeedMode::constant}},
             "keys: at each key at its time; constant: along the path at constant speed");
  CLI::Option* blur_option =
      app.add_option("--motion-blur", options.blur.subframes,
                     "Motion blur: N sub-frame scenes a frame over the shutter, beside the "
                     "frame's own; make render averages their images in linear light (1: none)")
          ->type_name("N")
          ->capture_default_str()
          ->check(whole_number(1, keyframe::kMaxSubframes));
  CLI::Option* shutter_option =
      app.add_option("--shutter", options.blur.shutter,
                     "With --motion-blur, the share of the frame interval the shutter is open, "
                     "centred on the frame's time (0.5: a 180-degree shutter)")
          ->type_name("S")
          ->capture_default_str()
          ->check(share_up_to_one());
  app.add_flag("--trail", options.trail,
               "Draw the path and the keys in every frame (one include beside the frames)");
  const CLI::Validator a_path(
      [](std::string& typed) -> std::string {
        return typed.empty() ? "needs a file name (or - for standard output)" : "";
      },
      "");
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
  CLI::Option* gltf_option =
      app.add_option("--gltf", options.gltf_path,
                     "Also write the whole animation, object and camera, as one glTF 2.0 asset "
                     "for 3D viewers and Blender: .glb (one file) or .gltf (with a .bin); "
                     "OUTPREFIX may then be left out")
          ->type_name("FILE.glb")
          ->check(CLI::Validator(
              [](std::string& typed) -> std::string {
                return typed.empty() ? "needs a file name ending in .glb or .gltf" : "";
              },
              ""));
  CLI::Option* gltf_mesh_option =
      app.add_option("--gltf-mesh", options.gltf_mesh_path,
                     "The object's model in the --gltf asset, a .glb or .gltf (default: the "
                     "template's glider)")
          ->type_name("FILE.glb")
          ->check(CLI::Validator(CLI::ExistingFile).description(""));
  CLI::Option* gltf_bake_option = app.add_flag(
      "--gltf-bake", options.gltf_bake,
      "In the --gltf asset, every channel one key a frame, also where glTF could hold the "
      "curve itself: for importers that interpolate otherwise (Blender 3.4)");
  app.add_flag("--check", options.check,
               "Check the keyframe file, the options and the template; write nothing");
  app.add_flag("--quiet", options.quiet, "Print no warnings");
  app.add_flag("--werror", options.werror, "Treat warnings as errors (exit status 1)");
  app.add_option("--max-frames", options.max_frames, "Refuse animations with more frames than this")
      ->type_name("N")
      ->capture_default_str()
      ->check(whole_number(std::uint64_t{1}, std::uint64_t{1} << 53));

  // --version must work without the required positionals.
  for (int i = 1; i < argc; ++i) {
    if (std::string(argv[i]) == "--version") {
      std::cout << "keyframe " << KEYFRAME_VERSION << '\n';
      return keyframe::kExitSuccess;
    }
  }
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    if (e.get_exit_code() == 0) return app.exit(e);  // --help
    std::string message = e.what();
    const std::vector<std::string> extras = app.remaining();
    for (const std::string& extra : extras) {
      if (extra.size() > 1 && extra[0] == '-') {
        message = "unknown option '" + extra + "'" + suggestion(app, extra);
        break;
      }
    }
    if (message == e.what() && !extras.empty()) {
      message = "unexpected argument '" + extras.front() + "': expected only INFILE and OUTPREFIX";
    }
    std::cerr << "keyframe: error: " << message << '\n' << kUsageLine;
    return keyframe::kExitUsageError;
  }
  // An option that would do nothing in the chosen mode is a mistake worth hearing of.
  using keyframe::CameraMode;
  const CameraMode mode = options.camera.mode;
  std::string misplaced;
  if (framing_option->count() > 0 && mode == CameraMode::fixed) {
    misplaced = "--framing applies to every --camera mode but fixed, which shows the whole path";
  } else if (direction_option->count() > 0 && mode != CameraMode::frame &&
             mode != CameraMode::track && mode != CameraMode::fixed) {
    misplaced = "--camera-direction applies to --camera frame, track and fixed, not " + camera_word;
  } else if (smooth_option->count() > 0 && mode != CameraMode::frame && mode != CameraMode::chase) {
    misplaced = "--camera-smooth applies to --camera frame and chase, not " + camera_word;
  }
  if (misplaced.empty() && tangents_option->count() > 0 &&
      options.interpolation.tangents == keyframe::TangentMode::time &&
      options.interpolation.translation == keyframe::TranslationMode::linear &&
      options.interpolation.rotation == keyframe::RotationMode::slerp) {
    misplaced =
        "--tangents time shapes a smooth curve: give --translation catmull-rom, centripetal or "
        "chordal, or --rotation bezier or squad (linear and slerp have no tangents)";
  }
  if (misplaced.empty() && shutter_option->count() > 0 && !options.blur.enabled()) {
    misplaced = "--shutter is the motion blur's: give --motion-blur N (2 to " +
                std::to_string(keyframe::kMaxSubframes) + ") too";
  }
  if (misplaced.empty() && options.blur.enabled() && options.output_prefix.empty() &&
      !options.check) {
    misplaced =
        "--motion-blur writes sub-frame scenes beside the frames: give OUTPREFIX (--poses "
        "and --gltf take the frames' own times)";
  }
  (void)blur_option;
  if (!misplaced.empty()) {
    std::cerr << "keyframe: error: " << misplaced << '\n' << kUsageLine;
    return keyframe::kExitUsageError;
  }
  (void)camera_option;
  if (options.poses_path == "-" && options.keys_path == "-") {
    std::cerr << "keyframe: error: --poses and --keys cannot both write to standard output\n"
              << kUsageLine;
    return keyframe::kExitUsageError;
  }
  for (const CLI::Option* gltf_only : {gltf_mesh_option, gltf_bake_option}) {
    if (gltf_only->count() > 0 && gltf_option->count() == 0) {
      std::cerr << "keyframe: error: " << gltf_only->get_name()
                << " shapes the --gltf asset: give --gltf FILE.glb too\n"
                << kUsageLine;
      return keyframe::kExitUsageError;
    }
  }
  if (options.output_prefix.empty() && !options.check && options.gltf_path.empty()) {
    std::cerr << "keyframe: error: OUTPREFIX is required (unless --gltf or --check is given)\n"
              << kUsageLine;
    return keyframe::kExitUsageError;
  }
  if (options.output_prefix.empty() && options.trail && !options.check) {
    std::cerr << "keyframe: error: --trail draws the path in the frames: give OUTPREFIX\n"
              << kUsageLine;
    return keyframe::kExitUsageError;
  }
  options.progress = ::isatty(STDERR_FILENO) == 1;
  options.track.spins = options.interpolation.spins;
  options.track.angle_unit = radians ? keyframe::AngleUnit::radians : keyframe::AngleUnit::degrees;
  return keyframe::run_animation(options, std::cerr);
}
