// scenery_check A.ppm B.ppm MIN_TEXTURE MIN_MOTION
//
// Two consecutive frames of a camera that travels with the object: the ground in
// the bottom quarter of the image (below the object, which is framed in the
// middle) must show a pattern (standard deviation of luminance at least
// MIN_TEXTURE: not one flat square, not fog) and must move between the frames (mean
// absolute difference of luminance at least MIN_MOTION): motion reads only through
// the scenery when the object stays put on screen.
#include <cmath>
#include <iostream>

#include "checker.hpp"

int main(int argc, char** argv) {
  const keyframe::test::Checker checker{"scenery_check", "A.ppm B.ppm MIN_TEXTURE MIN_MOTION"};
  checker.expect_arguments(argc, {4});
  const double min_texture = checker.number(argv[3], "MIN_TEXTURE");
  const double min_motion = checker.number(argv[4], "MIN_MOTION");
  const keyframe::test::Image a = checker.image(argv[1]), b = checker.image(argv[2]);
  if (a.width != b.width || a.height != b.height) {
    std::cerr << "the two frames differ in size\n";
    return 1;
  }
  double sum = 0, sum_squares = 0, difference = 0;
  long count = 0;
  for (int y = a.height * 3 / 4; y < a.height; ++y) {
    for (int x = 0; x < a.width; ++x) {
      const double l = a.luminance(x, y);
      sum += l;
      sum_squares += l * l;
      difference += std::fabs(l - b.luminance(x, y));
      ++count;
    }
  }
  const double mean = sum / count;
  const double texture = std::sqrt(std::fmax(0, sum_squares / count - mean * mean));
  const double motion = difference / count;
  const bool ok = texture >= min_texture && motion >= min_motion;
  std::cout << argv[1] << ": ground texture " << texture << " (at least " << argv[3] << "), motion "
            << motion << " (at least " << argv[4] << ")" << (ok ? ": ok\n" : ": FAIL\n");
  return ok ? 0 : 1;
}
