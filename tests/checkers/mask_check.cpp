// mask_check IMAGE.ppm [REFERENCE.ppm MAX_DIFFERENT_FRACTION]
//
// For a binary PPM (P6) rendered with KF_Scenery = false (white background, the object
// unlit, so dark): counts the object's pixels (any channel below half), and fails if
// there are none or if any lies on the image border (the object would be cut off).
// With a reference image, also fails if more than MAX_DIFFERENT_FRACTION of the object's
// pixels differ between the two masks.
#include <iostream>
#include <vector>

#include "checker.hpp"

namespace {

const keyframe::test::Checker checker{"mask_check",
                                      "IMAGE.ppm [REFERENCE.ppm MAX_DIFFERENT_FRACTION]"};

struct Mask {
  int width = 0, height = 0;
  std::vector<bool> object;
};

// The object's pixels: any channel below half.
Mask read_mask(const char* path) {
  const keyframe::test::Image image = checker.image(path);
  Mask mask;
  mask.width = image.width;
  mask.height = image.height;
  mask.object.assign(image.pixels(), false);
  for (std::size_t p = 0; p < image.pixels(); ++p) {
    for (int c = 0; c < 3; ++c) {
      if (image.channel(p, c) < 0.5) mask.object[p] = true;
    }
  }
  return mask;
}

}  // namespace

int main(int argc, char** argv) {
  checker.expect_arguments(argc, {1, 3});
  const double max_fraction = argc == 4 ? checker.number(argv[3], "MAX_DIFFERENT_FRACTION") : 0;
  const Mask image = read_mask(argv[1]);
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
    const Mask reference = read_mask(argv[2]);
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
    ok = ok && fraction <= max_fraction;
  }
  std::cout << (ok ? ": ok\n" : ": FAIL\n");
  return ok ? 0 : 1;
}
