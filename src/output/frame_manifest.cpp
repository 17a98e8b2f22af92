// The frame manifest (frame_manifest.hpp, docs/frame-manifest.md).
#include "keyframe/output/frame_manifest.hpp"

#include <stdexcept>

#include "keyframe/base/number_format.hpp"
#include "keyframe/output/frame_files.hpp"

namespace keyframe {
namespace {

constexpr int kManifestFormat = 1;

std::string name_part(std::string_view prefix) {
  const std::size_t slash = prefix.rfind('/');
  return std::string(slash == std::string_view::npos ? prefix : prefix.substr(slash + 1));
}

// The prefix's name part with '%' doubled: a literal in a printf (and ffmpeg) pattern.
std::string pattern_stem(std::string_view prefix, int digits) {
  std::string pattern;
  for (const char c : name_part(prefix)) {
    pattern += c;
    if (c == '%') pattern += '%';
  }
  return pattern + "%0" + std::to_string(digits) + "d";
}

// A POV-Ray string literal: '"' and '\' escaped.
std::string pov_string(std::string_view text) {
  std::string literal = "\"";
  for (const char c : text) {
    if (c == '"' || c == '\\') literal += '\\';
    literal += c;
  }
  return literal + "\"";
}

}  // namespace

std::string frame_manifest_path(std::string_view prefix) {
  return std::string(prefix) + "frames.txt";
}

std::string scene_pattern(std::string_view prefix, int digits) {
  return pattern_stem(prefix, digits) + ".pov";
}

std::string subframe_scene_pattern(std::string_view prefix, int digits) {
  return pattern_stem(prefix, digits) + "_s%02d.pov";
}

std::string image_pattern(std::string_view prefix, int digits) {
  return pattern_stem(prefix, digits) + ".png";
}

std::string frame_manifest_text(const FrameManifest& m) {
  const std::string name = name_part(m.prefix);
  if (name.find_first_of("\n\r") != std::string::npos) {
    throw std::runtime_error("the frame manifest " + frame_manifest_path(m.prefix) +
                             " cannot hold a prefix with a line break");
  }
  // POV-Ray's str(value, -digits, 0) pads with zeros as frame_path() does; the render
  // driver declares KF_Render_Frame (and KF_Render_Subframe) before it includes.
  const std::string pov_stem =
      "concat(" + pov_string(name) + ", str(KF_Render_Frame, -" + std::to_string(m.digits) + ", 0)";
  std::string text = "# keyframe's frames for the tools beside them (docs/frame-manifest.md)\n";
  const auto line = [&text](const char* key, const std::string& value) {
    text += key;
    text += '=';
    text += value;
    text += '\n';
  };
  line("format", std::to_string(kManifestFormat));
  line("prefix", name);
  line("frames", std::to_string(m.frames));
  line("digits", std::to_string(m.digits));
  line("subframes", std::to_string(m.subframes));
  line("shutter", format_number(m.shutter));
  line("fps", format_number(m.fps));
  line("t0", format_number(m.t0));
  line("width", std::to_string(m.width));
  line("height", std::to_string(m.height));
  for (const std::string& include : m.templates) line("template", include);
  line("scene", scene_pattern(m.prefix, m.digits));
  line("subframe_scene", subframe_scene_pattern(m.prefix, m.digits));
  line("image", image_pattern(m.prefix, m.digits));
  line("first", name_part(frame_path(m.prefix, 0, m.digits)));
  line("last", name_part(frame_path(m.prefix, m.frames > 0 ? m.frames - 1 : 0, m.digits)));
  line("pov_scene", pov_stem + ", \".pov\")");
  line("pov_subframe_scene", pov_stem + ", \"_s\", str(KF_Render_Subframe, -2, 0), \".pov\")");
  return text;
}

}  // namespace keyframe
