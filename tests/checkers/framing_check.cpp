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
#include <iostream>

#include "checker.hpp"

int main(int argc, char** argv) {
  const keyframe::test::Checker checker{
      "framing_check", "IMAGE.ppm FRAMING [MIN_BORDER_PX MAX_CENTRE_OFFSET_PX SIZE_TOLERANCE]"};
  checker.expect_arguments(argc, {2, 5});
  const double framing = checker.number(argv[2], "FRAMING");
  const int min_border = argc == 6 ? checker.whole(argv[3], "MIN_BORDER_PX") : 2;
  const double max_offset = argc == 6 ? checker.number(argv[4], "MAX_CENTRE_OFFSET_PX") : 2;
  const double tolerance = argc == 6 ? checker.number(argv[5], "SIZE_TOLERANCE") : 0.15;
  const keyframe::test::Image image = checker.image(argv[1]);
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
