// colour_check IMAGE.ppm MIN_SHARE
//
// The default glider is orange, red, green and blue; the default scenery is grey
// ground, pale fog and a blue sky. Fails unless at least MIN_SHARE of the pixels are
// warm or green (red or green channel well above blue,
// the pixel far from grey): that is, unless the glider is in sight and nothing hides it.
#include <algorithm>
#include <iostream>

#include "checker.hpp"

int main(int argc, char** argv) {
  const keyframe::test::Checker checker{"colour_check", "IMAGE.ppm MIN_SHARE"};
  checker.expect_arguments(argc, {2});
  const double min_share = checker.number(argv[2], "MIN_SHARE");
  const keyframe::test::Image image = checker.image(argv[1]);
  std::size_t coloured = 0;
  for (std::size_t p = 0; p < image.pixels(); ++p) {
    const double r = image.channel(p, 0), g = image.channel(p, 1), b = image.channel(p, 2);
    // The ground is grey (its green leads blue by 0.04), the fog and the sky blue: the
    // glider's orange, red and green lead blue by far more.
    if (std::max(r, g) > b + 0.15 && std::max({r, g, b}) - std::min({r, g, b}) > 0.15) ++coloured;
  }
  const double share = static_cast<double>(coloured) / image.pixels();
  const bool ok = share >= min_share;
  std::cout << argv[1] << ": " << share * 100
            << " % of the pixels show the object's colours (at least " << min_share * 100 << " %)"
            << (ok ? ": ok\n" : ": FAIL\n");
  return ok ? 0 : 1;
}
