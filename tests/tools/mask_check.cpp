// mask_check IMAGE.ppm [REFERENCE.ppm MAX_DIFFERENT_FRACTION]
//
// For a binary PPM (P6) rendered with KF_Scenery = false (white background, the object
// unlit, so dark): counts the object's pixels (any channel below half), and fails if
// there are none or if any lies on the image border (the object would be cut off).
// With a reference image, also fails if more than MAX_DIFFERENT_FRACTION of the object's
// pixels differ between the two masks.
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <iostream>
#include <string>
#include <vector>

namespace {

struct Mask {
  int width = 0, height = 0;
  std::vector<bool> object;
};

// The next header field, skipping white space and "# ..." comment lines.
template <typename T>
void read_field(std::istream& in, T& value) {
  in >> std::ws;
  while (in.peek() == '#') {
    std::string comment;
    std::getline(in, comment);
    in >> std::ws;
  }
  in >> value;
}

bool read_mask(const char* path, Mask& mask) {
  std::ifstream in(path, std::ios::binary);
  std::string magic;
  int max_value = 0;
  read_field(in, magic);
  read_field(in, mask.width);
  read_field(in, mask.height);
  read_field(in, max_value);
  in.get();  // the one white space byte before the pixels
  if (!in || magic != "P6" || max_value <= 0 || max_value > 65535) {
    std::cerr << path << ": not a binary PPM\n";
    return false;
  }
  const int bytes = max_value > 255 ? 2 : 1;
  std::vector<unsigned char> data(static_cast<std::size_t>(mask.width) * mask.height * 3 * bytes);
  in.read(reinterpret_cast<char*>(data.data()), static_cast<std::streamsize>(data.size()));
  if (!in) {
    std::cerr << path << ": truncated\n";
    return false;
  }
  mask.object.assign(static_cast<std::size_t>(mask.width) * mask.height, false);
  for (std::size_t p = 0; p < mask.object.size(); ++p) {
    for (int c = 0; c < 3; ++c) {
      const std::size_t at = (p * 3 + c) * bytes;
      const int v = bytes == 2 ? data[at] << 8 | data[at + 1] : data[at];
      if (2 * v < max_value) mask.object[p] = true;
    }
  }
  return true;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc != 2 && argc != 4) {
    std::cerr << "usage: mask_check IMAGE.ppm [REFERENCE.ppm MAX_DIFFERENT_FRACTION]\n";
    return 2;
  }
  Mask image;
  if (!read_mask(argv[1], image)) return 1;
  long pixels = 0, on_border = 0;
  for (int y = 0; y < image.height; ++y) {
    for (int x = 0; x < image.width; ++x) {
      if (!image.object[static_cast<std::size_t>(y) * image.width + x]) continue;
      ++pixels;
      if (x == 0 || y == 0 || x == image.width - 1 || y == image.height - 1) ++on_border;
    }
  }
  std::cout << argv[1] << ": object covers " << pixels << " pixels, " << on_border
            << " on the border";
  bool ok = pixels > 0 && on_border == 0;
  if (argc == 4) {
    Mask reference;
    if (!read_mask(argv[2], reference)) return 1;
    if (reference.width != image.width || reference.height != image.height) {
      std::cout << "; reference size differs\n";
      return 1;
    }
    long different = 0;
    for (std::size_t p = 0; p < image.object.size(); ++p)
      different += image.object[p] != reference.object[p];
    const double fraction = pixels > 0 ? static_cast<double>(different) / pixels : 1.0;
    std::cout << "; " << different << " pixels differ from the reference (" << fraction * 100
              << "%)";
    ok = ok && fraction <= std::atof(argv[3]);
  }
  std::cout << (ok ? ": ok\n" : ": FAIL\n");
  return ok ? 0 : 1;
}
