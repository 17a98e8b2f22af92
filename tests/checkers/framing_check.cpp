// framing_check IMAGE.ppm FRAMING [MIN_BORDER_PX MAX_CENTRE_OFFSET_PX SIZE_TOLERANCE]
//
// For a frame of a dark ball on a white background (tests/render/ball.inc): measures
// the ball's height in pixels and its centre, and fails unless the height is within
// SIZE_TOLERANCE (a share, default 0.15) of FRAMING times the image height, every
// ball pixel is at least MIN_BORDER_PX (2) from the border, and the ball's centre
// is within MAX_CENTRE_OFFSET_PX (2) of the image's. What it measures is the
// rendered image only: nothing of keyframe's camera code is used.
#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <iostream>

#include "ppm.hpp"

int main(int argc, char** argv) {
  if (argc != 3 && argc != 6) {
    std::cerr << "usage: framing_check IMAGE.ppm FRAMING [MIN_BORDER_PX MAX_CENTRE_OFFSET_PX "
                 "SIZE_TOLERANCE]\n";
    return 2;
  }
  keyframe::test::Image image;
  if (!keyframe::test::read_ppm(argv[1], image)) return 1;
  const double framing = std::atof(argv[2]);
  const int min_border = argc == 6 ? std::atoi(argv[3]) : 2;
  const double max_offset = argc == 6 ? std::atof(argv[4]) : 2;
  const double tolerance = argc == 6 ? std::atof(argv[5]) : 0.15;
  int top = image.height, bottom = -1, left = image.width, right = -1;
  for (int y = 0; y < image.height; ++y) {
    for (int x = 0; x < image.width; ++x) {
      if (image.luminance(x, y) >= 0.5) continue;
      top = std::min(top, y);
      bottom = std::max(bottom, y);
      left = std::min(left, x);
      right = std::max(right, x);
    }
  }
  std::cout << argv[1] << ": ";
  if (bottom < 0) {
    std::cout << "no ball: FAIL\n";
    return 1;
  }
  const double height_share = (bottom - top + 1) / double(image.height);
  const int border = std::min({top, left, image.height - 1 - bottom, image.width - 1 - right});
  const double dx = (left + right + 1) / 2.0 - image.width / 2.0;
  const double dy = (top + bottom + 1) / 2.0 - image.height / 2.0;
  const double offset = std::hypot(dx, dy);
  const bool size_ok = std::fabs(height_share - framing) <= tolerance * framing;
  const bool ok = size_ok && border >= min_border && offset <= max_offset;
  std::cout << "ball " << bottom - top + 1 << " px high (" << height_share << " of the image, "
            << "expected " << framing << "), " << border << " px from the border, centre " << offset
            << " px from the image's" << (ok ? ": ok\n" : ": FAIL\n");
  return ok ? 0 : 1;
}
