// objects_check IMAGE.ppm MIN_PIXELS NAME=R,G,B...
//
// A scene's frame rendered with every object a self-lit ball of its own colour on
// black, without antialiasing (tests/render/scene-check): fails unless each NAME's
// colour covers at least MIN_PIXELS pixels, that is unless every object is placed and
// in view. A pixel is an object's when every channel is within 0.1 of its colour, and
// no pixel is left over that is neither black nor any object's (a ball drawn in a
// colour no object has, or blended with the background, would be one).
#include <cmath>
#include <iostream>
#include <string>
#include <vector>

#include "checker.hpp"

namespace {

struct Member {
  std::string name;
  double rgb[3] = {0, 0, 0};
  long pixels = 0;
};

bool near(const keyframe::test::Image& image, std::size_t pixel, const double (&rgb)[3]) {
  for (int c = 0; c < 3; ++c) {
    if (std::fabs(image.channel(pixel, c) - rgb[c]) > 0.1) return false;
  }
  return true;
}

}  // namespace

int main(int argc, char** argv) {
  const keyframe::test::Checker checker{"objects_check", "IMAGE.ppm MIN_PIXELS NAME=R,G,B..."};
  checker.expect_at_least(argc, 3);
  const double min_pixels = checker.number(argv[2], "MIN_PIXELS");
  std::vector<Member> members;
  for (int i = 3; i < argc; ++i) {
    const std::string spec = argv[i];
    const std::size_t equals = spec.find('=');
    if (equals == std::string::npos) checker.usage("'" + spec + "' is not NAME=R,G,B");
    Member member;
    member.name = spec.substr(0, equals);
    const std::vector<std::string> parts = keyframe::test::split_csv(spec.substr(equals + 1));
    if (parts.size() != 3) checker.usage("'" + spec + "' is not NAME=R,G,B");
    for (int c = 0; c < 3; ++c) member.rgb[c] = checker.number(parts[c].c_str(), "a colour");
    members.push_back(member);
  }
  const keyframe::test::Image image = checker.image(argv[1]);
  const double black[3] = {0, 0, 0};
  long other = 0;
  for (std::size_t p = 0; p < image.pixels(); ++p) {
    bool counted = near(image, p, black);
    for (Member& member : members) {
      if (!counted && near(image, p, member.rgb)) {
        ++member.pixels;
        counted = true;
      }
    }
    if (!counted) ++other;
  }
  bool ok = other == 0;
  std::cout << argv[1] << ":";
  for (const Member& member : members) {
    std::cout << " " << member.name << " " << member.pixels << " px";
    ok = ok && member.pixels >= min_pixels;
  }
  std::cout << ", " << other << " px of no object's colour (each object at least " << min_pixels
            << " px, none of no colour)" << (ok ? ": ok\n" : ": FAIL\n");
  return ok ? 0 : 1;
}
