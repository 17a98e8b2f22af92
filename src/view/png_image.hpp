// PNG files for the viewer: its screenshots (RGBA), and POV-Ray's picture of the
// moment shown (`P`), read back. libpng does the format.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

namespace keyframe::view {

struct RgbaImage {
  int width = 0, height = 0;
  std::vector<std::uint8_t> pixels;  // RGBA, top row first
};

// Writes the image whole or not at all (a temporary file renamed into place); throws
// std::runtime_error naming the file.
void write_png(const std::string& path, const RgbaImage& image);

// Reads any PNG as 8-bit RGBA; throws std::runtime_error naming the file.
RgbaImage read_png(const std::string& path);

}  // namespace keyframe::view
