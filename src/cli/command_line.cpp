// The command line of keyframe and keyframe-view: the option table, then the rules.
#include "command_line.hpp"

#include <unistd.h>

#include <CLI/CLI.hpp>
#include <filesystem>
#include <iostream>
#include <string>
#include <vector>

#include "keyframe/cli/option_rules.hpp"
#include "option_checks.hpp"
#include "option_table.hpp"

namespace keyframe::cli {

namespace {

constexpr const char* kUsageLine =
    "usage: keyframe [options] INFILE OUTPREFIX, keyframe --gltf FILE.glb [options] INFILE, "
    "or keyframe [options] INFILE to watch it ('keyframe --help' lists the options)\n";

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

}  // namespace

std::optional<int> parse_command_line(int argc, char** argv, AnimationOptions& options) {
  options.template_path = default_template_path();

  CLI::App app{
      "keyframe: animates one object from a keyframe file and writes one POV-Ray scene per "
      "frame.\nEach line of INFILE is a key: t, x, y, z, xa, ya, za, theta (seconds, position, "
      "rotation axis, angle).\nFrames are written as OUTPREFIX0000.pov, OUTPREFIX0001.pov, ...; "
      "render them with povray.\nWith no OUTPREFIX the animation plays in a window, and plays "
      "again whenever INFILE is saved (press H there for the keys).",
      "keyframe"};
  OptionTable table;
  add_options(app, options, table);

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
  const std::string rule = keyframe::option_rule_violation(options, table.given());
  if (!rule.empty()) {
    std::cerr << "keyframe: error: " << rule << '\n' << kUsageLine;
    return keyframe::kExitUsageError;
  }
  options.progress = ::isatty(STDERR_FILENO) == 1;
  options.track.spins = options.interpolation.spins;
  options.track.angle_unit =
      table.radians ? keyframe::AngleUnit::radians : keyframe::AngleUnit::degrees;
  return std::nullopt;
}

}  // namespace keyframe::cli
