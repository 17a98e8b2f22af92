// Reading binary PPM (P6) images, as POV-Ray writes them with +FP, for the image
// checks of the render tests.
#pragma once

#include <fstream>
#include <iostream>
#include <string>
#include <vector>

namespace keyframe::test {

struct Image {
  int width = 0, height = 0;
  std::vector<double> rgb;  // 0 .. 1 a channel, three a pixel, row by row from the top
  std::size_t pixels() const { return static_cast<std::size_t>(width) * height; }
  double channel(std::size_t pixel, int c) const { return rgb[pixel * 3 + c]; }
  double luminance(std::size_t pixel) const {
    return 0.2126 * channel(pixel, 0) + 0.7152 * channel(pixel, 1) + 0.0722 * channel(pixel, 2);
  }
  double luminance(int x, int y) const {
    return luminance(static_cast<std::size_t>(y) * width + x);
  }
};

// The next header field, skipping white space and "# ..." comment lines.
template <typename T>
void read_ppm_field(std::istream& in, T& value) {
  in >> std::ws;
  while (in.peek() == '#') {
    std::string comment;
    std::getline(in, comment);
    in >> std::ws;
  }
  in >> value;
}

inline bool read_ppm(const char* path, Image& image) {
  std::ifstream in(path, std::ios::binary);
  std::string magic;
  int max_value = 0;
  read_ppm_field(in, magic);
  read_ppm_field(in, image.width);
  read_ppm_field(in, image.height);
  read_ppm_field(in, max_value);
  in.get();  // the one white space byte before the pixels
  if (!in || magic != "P6" || max_value <= 0 || max_value > 65535 || image.width <= 0 ||
      image.height <= 0) {
    std::cerr << path << ": not a binary PPM\n";
    return false;
  }
  const int bytes = max_value > 255 ? 2 : 1;
  std::vector<unsigned char> data(static_cast<std::size_t>(image.width) * image.height * 3 * bytes);
  in.read(reinterpret_cast<char*>(data.data()), static_cast<std::streamsize>(data.size()));
  if (!in) {
    std::cerr << path << ": truncated\n";
    return false;
  }
  image.rgb.resize(image.pixels() * 3);
  for (std::size_t i = 0; i < image.rgb.size(); ++i) {
    const std::size_t at = i * bytes;
    image.rgb[i] = (bytes == 2 ? data[at] << 8 | data[at + 1] : data[at]) / double(max_value);
  }
  return true;
}

}  // namespace keyframe::test
