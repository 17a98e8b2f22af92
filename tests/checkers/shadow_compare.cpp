// shadow_compare POV.png BARE.png VIEW.png MATTE.png [MAX_CENTROID_PX MAX_AREA_FRACTION]
//
// Measures the object's shadow in POV-Ray's frame and in the viewer's picture of the
// same moment, and fails unless the two shadows' centroids are within MAX_CENTROID_PX
// (default 1) of each other and their areas within MAX_AREA_FRACTION (default 0.1) of
// POV-Ray's. The viewer's shadow test (tests/view/shadow-agreement):
//   - POV.png: POV-Ray's render of the frame, the default template, shadow and all;
//   - BARE.png: the same frame with the object casting no shadow (no_shadow);
//   - VIEW.png: the viewer's --screenshot of that moment, the same size;
//   - MATTE.png: the viewer's --background transparent matte of it, which says where
//     the object is (its alpha), to be left out.
// A pixel is in shadow where its luminance, in linear light, is less than 0.45 of
// BARE's. In shadow the ground keeps 0.21 of its light (the ambient and the fill
// without the sun), or up to 0.4 where the ground fog adds its own; outside it POV.png
// and BARE.png are the same image. A dark square of the checker is 0.49 of a light one,
// so where the viewer has a square's edge a pixel off from POV-Ray's, that is not
// taken for shadow (its multisampled edges are between the two). Pixels within 2
// of the object (the matte's alpha over 0) are left out of both: there the object
// itself, and POV-Ray's self-shadowing, which BARE lacks, differ.
//
// Prints both shadows' centroids (x right, y down from the top left corner, a pixel's
// centre at + 0.5) and areas, then ": ok" (exit 0) or ": FAIL" (exit 1); 1 too for an
// image that cannot be read, images of different sizes, or no shadow in POV.png (the
// moment would test nothing); 2 on bad usage.
#include <png.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <iomanip>
#include <iostream>
#include <vector>

#include "checker.hpp"

namespace {

constexpr double kShadowShare = 0.45;  // of BARE's luminance, and less: in shadow
constexpr int kObjectMargin = 2;       // pixels about the matte's object left out

struct Picture {
  int width = 0, height = 0;
  std::vector<double> luminance, alpha;  // linear, 0 .. 1, row by row from the top
};

// Any PNG read through libpng's simplified API as 16-bit linear RGBA, or exit 1.
Picture read_picture(const char* path) {
  png_image image;
  std::memset(&image, 0, sizeof image);
  image.version = PNG_IMAGE_VERSION;
  if (!png_image_begin_read_from_file(&image, path)) {
    std::cerr << "shadow_compare: cannot read " << path << ": " << image.message << "\n";
    std::exit(1);
  }
  Picture picture;
  picture.width = static_cast<int>(image.width);
  picture.height = static_cast<int>(image.height);
  image.format = PNG_FORMAT_LINEAR_RGB_ALPHA;
  std::vector<png_uint_16> pixels(PNG_IMAGE_SIZE(image) / sizeof(png_uint_16));
  if (!png_image_finish_read(&image, nullptr, pixels.data(), 0, nullptr)) {
    std::cerr << "shadow_compare: cannot read " << path << ": " << image.message << "\n";
    png_image_free(&image);
    std::exit(1);
  }
  const std::size_t count = pixels.size() / 4;
  picture.luminance.resize(count);
  picture.alpha.resize(count);
  for (std::size_t i = 0; i < count; ++i) {
    const png_uint_16* p = &pixels[i * 4];
    picture.luminance[i] = (0.2126 * p[0] + 0.7152 * p[1] + 0.0722 * p[2]) / 65535.0;
    picture.alpha[i] = p[3] / 65535.0;
  }
  return picture;
}

struct Shadow {
  double x = 0, y = 0;
  int area = 0;
};

// The pixels of `picture` in shadow against `bare`, where `keep` allows.
Shadow measure(const Picture& picture, const Picture& bare, const std::vector<bool>& keep) {
  Shadow s;
  double sum_x = 0, sum_y = 0;
  for (int y = 0; y < picture.height; ++y) {
    for (int x = 0; x < picture.width; ++x) {
      const std::size_t i = static_cast<std::size_t>(y) * static_cast<std::size_t>(picture.width) +
                            static_cast<std::size_t>(x);
      if (!keep[i] || !(picture.luminance[i] < kShadowShare * bare.luminance[i])) continue;
      ++s.area;
      sum_x += x + 0.5;
      sum_y += y + 0.5;
    }
  }
  if (s.area > 0) {
    s.x = sum_x / s.area;
    s.y = sum_y / s.area;
  }
  return s;
}

void print(const char* label, const Shadow& s) {
  std::cout << label << ": shadow centroid (" << s.x << ", " << s.y << ") px, area " << s.area
            << " px\n";
}

}  // namespace

int main(int argc, char** argv) {
  const keyframe::test::Checker checker{
      "shadow_compare", "POV.png BARE.png VIEW.png MATTE.png [MAX_CENTROID_PX MAX_AREA_FRACTION]"};
  checker.expect_arguments(argc, {4, 6});
  const double max_px = argc == 7 ? checker.number(argv[5], "MAX_CENTROID_PX") : 1;
  const double max_fraction = argc == 7 ? checker.number(argv[6], "MAX_AREA_FRACTION") : 0.1;
  std::cout << std::fixed << std::setprecision(3);

  const Picture pov = read_picture(argv[1]), bare = read_picture(argv[2]);
  const Picture view = read_picture(argv[3]), matte = read_picture(argv[4]);
  for (int n = 2; n <= 4; ++n) {
    const Picture& other = n == 2 ? bare : n == 3 ? view : matte;
    if (other.width != pov.width || other.height != pov.height) {
      std::cerr << "shadow_compare: " << argv[1] << " is " << pov.width << "x" << pov.height << ", "
                << argv[n] << " " << other.width << "x" << other.height << ": not the same size\n";
      return 1;
    }
  }
  // Every pixel but those within kObjectMargin of the object.
  std::vector<bool> keep(pov.luminance.size(), true);
  int object = 0;
  for (int y = 0; y < pov.height; ++y) {
    for (int x = 0; x < pov.width; ++x) {
      if (!(matte.alpha[static_cast<std::size_t>(y * pov.width + x)] > 0)) continue;
      ++object;
      for (int v = std::max(0, y - kObjectMargin); v <= std::min(pov.height - 1, y + kObjectMargin);
           ++v) {
        for (int u = std::max(0, x - kObjectMargin);
             u <= std::min(pov.width - 1, x + kObjectMargin); ++u) {
          keep[static_cast<std::size_t>(v * pov.width + u)] = false;
        }
      }
    }
  }
  if (object == 0) {
    std::cerr << "shadow_compare: " << argv[4] << ": no object (no pixel of alpha over 0)\n";
    return 1;
  }
  const Shadow expected = measure(pov, bare, keep), seen = measure(view, bare, keep);
  print(argv[1], expected);
  print(argv[3], seen);
  if (expected.area == 0) {
    std::cerr << "shadow_compare: " << argv[1] << ": no shadow against " << argv[2]
              << ": the moment tests nothing\n";
    return 1;
  }
  if (seen.area == 0) {
    std::cout << "no shadow in " << argv[3] << ": FAIL\n";
    return 1;
  }
  const double apart = std::hypot(seen.x - expected.x, seen.y - expected.y);
  const double share = std::fabs(seen.area - expected.area) / expected.area;
  const bool ok = apart <= max_px && share <= max_fraction;
  std::cout << "shadows' centroids " << apart << " px apart (at most " << max_px
            << "), areas differ by " << std::setprecision(1) << 100 * share << " % (at most "
            << 100 * max_fraction << " %)" << (ok ? ": ok" : ": FAIL") << "\n";
  return ok ? 0 : 1;
}
