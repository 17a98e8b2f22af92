// mask_check IMAGE.ppm [REFERENCE.ppm MAX_DIFFERENT_FRACTION]
//
// For a binary PPM (P6) rendered with KF_Scenery = false (white background, the object
// unlit, so dark): counts the object's pixels (any channel below half), and fails if
// there are none or if any lies on the image border (the object would be cut off).
// With a reference image, also fails if more than MAX_DIFFERENT_FRACTION of the object's
// pixels differ between the two masks.
#include <cstdlib>
#include <iostream>
#include <vector>

#include "ppm.hpp"

namespace {

struct Mask {
  int width = 0, height = 0;
  std::vector<bool> object;
};

// The object's pixels: any channel below half.
bool read_mask(const char* path, Mask& mask) {
  keyframe::test::Image image;
  if (!keyframe::test::read_ppm(path, image)) return false;
  mask.width = image.width;
  mask.height = image.height;
  mask.object.assign(image.pixels(), false);
  for (std::size_t p = 0; p < image.pixels(); ++p) {
    for (int c = 0; c < 3; ++c) {
      if (image.channel(p, c) < 0.5) mask.object[p] = true;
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
