// group_framing_check FRAMING SCENE.pov IMAGE.ppm NAME:WEIGHT...
//
// For a frame of a scene file's objects, each a self-lit ball of its own colour on black
// (the `pov` includes of tests/render/group-framing-check: the first NAME red, the
// second green, the third blue), as POV-Ray rendered SCENE.pov into IMAGE.ppm. From the scene's declared numbers alone
// (KF_<NAME>_Position and _Radius, KF_Camera_Location, _Look_At and _Angle) and the
// given weights, it computes the group's aim c (the weighted mean of the framed members'
// origins) and reach R (the largest |p_i - c| + r_i), and the share of the image the
// members' balls reach from its centre as --framing counts it (the larger of the share
// of half the height up or down and of half the width across), from each ball's exact
// silhouette through the declared camera (its location, look_at, sky and angle): the
// planes through the camera tangent to the ball. It fails unless
//   - the view looks at c (within 1e-9, as camera_check's aim, or 1e-9 of R where R is
//     larger: the scene's numbers have 10 decimals), and that share is at most
//     FRAMING (1e-6): the lens frames the members within FRAMING, and never narrower;
//   - every member's ball is in the image with no pixel on its border row or column;
//   - the group's extent in pixels, the farthest ball pixel from the image's centre
//     (where c is) up or down in half heights, or across in half widths, is that share
//     within 15 %, the tolerance of one object's framing test
//     (tests/render/framing-check).
// A frame whose share is FRAMING (1e-6) is "tight": the group fills FRAMING itself;
// elsewhere the planned lens, smooth about a quick change of the members' extent, frames
// it smaller, and the line says by how much.
#include <algorithm>
#include <cmath>
#include <iostream>
#include <map>
#include <stdexcept>
#include <string>
#include <vector>

#include "checker.hpp"
#include "scene_text.hpp"
#include "vec3.hpp"

namespace {

using V = keyframe::test::V3;

struct Member {
  std::string name;
  double weight = 0, radius = 0;
  V position;
};

// Where a member's ball is in the image: its pixels' box, and the farthest of them from
// the image's centre (a pixel's centre, plus half a pixel: a disc of radius rho pixels
// spans about 2 rho rows).
struct Ball {
  int pixels = 0, top = 1 << 30, bottom = -1, left = 1 << 30, right = -1;
  double reach = 0;  // up or down in half heights, or across in half widths
};

// The ball a pixel belongs to: the index of its one bright channel (red, green, blue),
// or -1 for the black background (and for a colour no ball has).
int ball_of(const keyframe::test::Image& image, int x, int y) {
  const std::size_t pixel = std::size_t(y) * image.width + x;
  int ball = -1;
  for (int c = 0; c < 3; ++c) {
    if (image.channel(pixel, c) < 0.5) continue;
    if (ball >= 0) return -1;
    ball = c;
  }
  return ball;
}

std::vector<Ball> measure_balls(const keyframe::test::Image& image, std::size_t count) {
  std::vector<Ball> balls(count);
  for (int y = 0; y < image.height; ++y) {
    for (int x = 0; x < image.width; ++x) {
      const int i = ball_of(image, x, y);
      if (i < 0 || std::size_t(i) >= count) continue;
      Ball& b = balls[i];
      ++b.pixels;
      b.top = std::min(b.top, y), b.bottom = std::max(b.bottom, y);
      b.left = std::min(b.left, x), b.right = std::max(b.right, x);
      const double across = (std::fabs(x + 0.5 - image.width / 2.0) + 0.5) / (image.width / 2.0);
      const double high = (std::fabs(y + 0.5 - image.height / 2.0) + 0.5) / (image.height / 2.0);
      b.reach = std::max({b.reach, across, high});
    }
  }
  return balls;
}

V vector_of(const std::map<std::string, std::vector<double>>& declared, const std::string& name) {
  const std::vector<double>& v = declared.at(name);
  return V{v.at(0), v.at(1), v.at(2)};
}

}  // namespace

int main(int argc, char** argv) {
  const keyframe::test::Checker checker{"group_framing_check",
                                        "FRAMING SCENE.pov IMAGE.ppm NAME:WEIGHT..."};
  checker.expect_at_least(argc, 4);
  if (argc - 4 > 3) checker.usage("at most three members: one colour channel each");
  const double framing = checker.number(argv[1], "FRAMING");
  const auto declared = keyframe::test::read_declarations(argv[2]);
  std::vector<Member> members;
  for (int a = 4; a < argc; ++a) {
    const std::string arg = argv[a];
    const std::size_t colon = arg.find(':');
    if (colon == std::string::npos) checker.usage("'" + arg + "' is not NAME:WEIGHT");
    members.push_back({arg.substr(0, colon), 0, 0, {}});
    members.back().weight = checker.number(arg.c_str() + colon + 1, arg + "'s WEIGHT");
  }
  V aim, location, look_at, sky;
  double angle = 0, total = 0;
  try {
    for (Member& m : members) {
      m.position = vector_of(declared, "KF_" + m.name + "_Position");
      m.radius = declared.at("KF_" + m.name + "_Radius").at(0);
      aim = aim + m.position * m.weight;
      total += m.weight;
    }
    location = vector_of(declared, "KF_Camera_Location");
    look_at = vector_of(declared, "KF_Camera_Look_At");
    sky = vector_of(declared, "KF_Camera_Sky");
    angle = declared.at("KF_Camera_Angle").at(0);
  } catch (const std::out_of_range&) {
    std::cerr << argv[2] << ": a KF_ declaration is missing\n";
    return 1;
  }
  aim = aim * (1 / total);
  double reach = 0;
  for (const Member& m : members) {
    if (m.weight > 0) reach = std::max(reach, norm(m.position - aim) + m.radius);
  }
  const keyframe::test::Image image = checker.image(argv[3]);
  // The view's axes as POV-Ray's look_at camera makes them, and each ball's reach across
  // and up: the tangent planes through the camera meet the image plane at
  // (x z +- r sqrt(x^2 + z^2 - r^2)) / (z^2 - r^2).
  const double tan_half_across = std::tan(angle * M_PI / 360);
  const double tan_half_high = tan_half_across * image.height / image.width;
  const V forward = (look_at - location) * (1 / norm(look_at - location));
  V right = cross(sky, forward);
  right = right * (1 / norm(right));
  const V up = cross(forward, right);
  double share = 0;
  for (const Member& m : members) {
    if (m.weight <= 0) continue;
    const V d = m.position - location;
    const double z = dot(d, forward), r = m.radius;
    if (!(z > r)) share = INFINITY;
    const double zz = (z - r) * (z + r);
    for (const auto& [offset, half] : {std::pair{std::fabs(dot(d, right)), tan_half_across},
                                       std::pair{std::fabs(dot(d, up)), tan_half_high}}) {
      share = std::max(share, (offset * z + r * std::sqrt(offset * offset + zz)) / zz / half);
    }
  }
  const double off_aim = norm(look_at - aim);

  const std::vector<Ball> balls = measure_balls(image, members.size());
  double extent = 0;
  int border = image.width + image.height;
  bool every_ball = true;
  for (std::size_t i = 0; i < balls.size(); ++i) {
    const Ball& b = balls[i];
    if (b.pixels == 0) {
      std::cout << argv[3] << ": " << members[i].name << "'s ball is not in the image\n";
      every_ball = false;
      continue;
    }
    extent = std::max(extent, b.reach);
    border =
        std::min({border, b.top, b.left, image.height - 1 - b.bottom, image.width - 1 - b.right});
  }
  const double measured = extent;
  const bool aim_ok = off_aim <= 1e-9 * std::max(1.0, reach),
             lens_ok = share <= framing * (1 + 1e-6);
  const bool extent_ok = std::fabs(measured - share) <= 0.15 * share;
  const bool ok = every_ball && border >= 1 && aim_ok && lens_ok && extent_ok;
  const bool tight = share >= framing * (1 - 1e-6);
  std::cout << argv[3] << ": reach " << reach << ", the balls' silhouettes reach " << share
            << " of the image (" << (tight ? "tight" : "planned") << ", " << share / framing
            << " of " << framing << "), the balls reach " << measured << " (" << measured / share
            << " of it), "
            << "nearest the border " << border << " px, look-at " << off_aim << " from the aim"
            << (ok ? ": ok\n" : ": FAIL");
  if (ok) return 0;
  if (!every_ball) std::cout << " (a ball is missing)";
  if (border < 1) std::cout << " (a ball touches the border)";
  if (!aim_ok) std::cout << " (the look-at is not the aim)";
  if (!lens_ok) std::cout << " (the lens frames the group larger than FRAMING)";
  if (!extent_ok)
    std::cout << " (the balls' extent in pixels is not their silhouettes' within 15 %)";
  std::cout << "\n";
  return 1;
}
