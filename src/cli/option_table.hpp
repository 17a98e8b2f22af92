// keyframe's command line: every option, its help, its check, and where it goes.
#pragma once

#include <CLI/CLI.hpp>
#include <string>

#include "keyframe/cli/option_rules.hpp"
#include "keyframe/load/animation_options.hpp"

namespace keyframe::cli {

// What the table parses besides AnimationOptions, and the options whose being given
// the rules (cli/option_rules.hpp) look at.
struct OptionTable {
  bool version = false;
  bool radians = false;
  std::string camera_word = "frame";  // --camera as typed
  CLI::Option* framing = nullptr;
  CLI::Option* direction = nullptr;
  CLI::Option* smooth = nullptr;
  CLI::Option* tangents = nullptr;
  CLI::Option* shutter = nullptr;
  CLI::Option* gltf = nullptr;
  CLI::Option* gltf_mesh = nullptr;
  CLI::Option* gltf_bake = nullptr;
  CLI::Option* screenshot = nullptr;
  CLI::Option* at = nullptr;
  CLI::Option* at_frame = nullptr;
  CLI::Option* background = nullptr;

  GivenOptions given() const;
};

// Adds every option and positional to `app`: values go to `options` and `table`.
void add_options(CLI::App& app, AnimationOptions& options, OptionTable& table);

}  // namespace keyframe::cli
