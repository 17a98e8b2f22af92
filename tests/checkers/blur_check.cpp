// blur_check BLURRED.ppm UNBLURRED.ppm OPENING.ppm CLOSING.ppm SRGB_MEAN.ppm
//            [THRESHOLD END_PX CENTRE_PX LIGHT_TOLERANCE MIN_LOSS MAX_LOSS]
//
// A fast bright ball on black (tests/render/bright-ball.inc), 8-bit sRGB images:
//   BLURRED    the frame rendered with motion blur;
//   UNBLURRED  the same frame without blur;
//   OPENING, CLOSING  the ball unblurred at the times the shutter opens and closes;
//   SRGB_MEAN  the frame's sub-frames averaged in their sRGB-encoded values.
// Every value is decoded to linear light with the sRGB transfer function
// (IEC 61966-2-1), written here: nothing of keyframe or of ImageMagick's colour
// handling decides what the numbers mean.
//
// Passes when
//   - the streak (the pixels brighter than THRESHOLD, default 0.01 of the ball's
//     linear light) has the bounding box of the two reference balls together within
//     END_PX (2) on each of its four sides, and the references are far enough apart
//     (4 END_PX) that a ball which did not streak would fail;
//   - the centroid of the blurred frame's light is the unblurred frame's within
//     CENTRE_PX (0.15): the shutter is centred on the frame's time, so the mean pose
//     is the frame's. (The ball nears the camera and grows 5 % over the shutter,
//     which moves the centroid about 0.05 px towards the closing; a sub-frame left
//     out at one end of 16 moves it half a step, 0.35 px, too little for END_PX.)
//   - the blurred frame's total linear light is the unblurred frame's within
//     LIGHT_TOLERANCE (0.02): averaging in linear light keeps the light;
//   - the sRGB-mean frame fails that light check, short by MIN_LOSS to MAX_LOSS
//     (0.15 to 0.40): the check catches averaging the encoded values, by the margin
//     the issue expects for this scene.
// Prints one summary line.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <iostream>

#include "checker.hpp"

namespace {

// IEC 61966-2-1: the encoded value V in [0, 1] to linear light.
double srgb_to_linear(double v) {
  return v <= 0.04045 ? v / 12.92 : std::pow((v + 0.055) / 1.055, 2.4);
}

struct Box {
  int left, top, right, bottom;  // inclusive pixel bounds; right < left: empty
  bool empty() const { return right < left; }
};

// The linear value of a pixel: the mean of its three decoded channels (the ball is
// white: they are equal up to rounding).
double linear(const keyframe::test::Image& image, std::size_t pixel) {
  return (srgb_to_linear(image.channel(pixel, 0)) + srgb_to_linear(image.channel(pixel, 1)) +
          srgb_to_linear(image.channel(pixel, 2))) /
         3;
}

double total_light(const keyframe::test::Image& image) {
  double sum = 0;
  for (std::size_t p = 0; p < image.pixels(); ++p) sum += linear(image, p);
  return sum;
}

// The centroid of the image's linear light, in pixels (a pixel's centre at +0.5).
void centroid(const keyframe::test::Image& image, double& cx, double& cy) {
  double sum = 0, sx = 0, sy = 0;
  for (int y = 0; y < image.height; ++y) {
    for (int x = 0; x < image.width; ++x) {
      const double v = linear(image, static_cast<std::size_t>(y) * image.width + x);
      sum += v;
      sx += v * (x + 0.5);
      sy += v * (y + 0.5);
    }
  }
  cx = sum > 0 ? sx / sum : 0;
  cy = sum > 0 ? sy / sum : 0;
}

Box extent(const keyframe::test::Image& image, double threshold) {
  Box box{image.width, image.height, -1, -1};
  for (int y = 0; y < image.height; ++y) {
    for (int x = 0; x < image.width; ++x) {
      if (linear(image, static_cast<std::size_t>(y) * image.width + x) <= threshold) continue;
      box.left = std::min(box.left, x);
      box.top = std::min(box.top, y);
      box.right = std::max(box.right, x);
      box.bottom = std::max(box.bottom, y);
    }
  }
  return box;
}

std::string describe(const Box& box) {
  char text[80];
  std::snprintf(text, sizeof text, "x %d..%d, y %d..%d", box.left, box.right, box.top, box.bottom);
  return text;
}

}  // namespace

int main(int argc, char** argv) {
  const keyframe::test::Checker checker{
      "blur_check",
      "BLURRED.ppm UNBLURRED.ppm OPENING.ppm CLOSING.ppm SRGB_MEAN.ppm "
      "[THRESHOLD END_PX CENTRE_PX LIGHT_TOLERANCE MIN_LOSS MAX_LOSS]"};
  checker.expect_arguments(argc, {5, 11});
  const bool given = argc == 12;
  const double threshold = given ? checker.number(argv[6], "THRESHOLD") : 0.01;
  const int end_px = given ? checker.whole(argv[7], "END_PX") : 2;
  const double centre_px = given ? checker.number(argv[8], "CENTRE_PX") : 0.15;
  const double light_tolerance = given ? checker.number(argv[9], "LIGHT_TOLERANCE") : 0.02;
  const double min_loss = given ? checker.number(argv[10], "MIN_LOSS") : 0.15;
  const double max_loss = given ? checker.number(argv[11], "MAX_LOSS") : 0.40;

  keyframe::test::Image blurred, unblurred, opening, closing, srgb_mean;
  for (auto [path, image] : {std::pair{argv[1], &blurred},
                             {argv[2], &unblurred},
                             {argv[3], &opening},
                             {argv[4], &closing},
                             {argv[5], &srgb_mean}}) {
    *image = checker.image(path);
    if (image->width != blurred.width || image->height != blurred.height) {
      std::cerr << path << ": " << image->width << "x" << image->height << ", not " << blurred.width
                << "x" << blurred.height << " like " << argv[1] << "\n";
      return 1;
    }
  }

  bool ok = true;
  std::string problems;
  const auto fail = [&](const std::string& why) {
    ok = false;
    problems += "; " + why;
  };

  // The streak against the two poses the shutter spans.
  const Box streak = extent(blurred, threshold), open = extent(opening, threshold),
            close = extent(closing, threshold);
  if (open.empty() || close.empty()) {
    std::cout << "blur_check: no ball in " << (open.empty() ? argv[3] : argv[4]) << ": FAIL\n";
    return 1;
  }
  const Box reference{std::min(open.left, close.left), std::min(open.top, close.top),
                      std::max(open.right, close.right), std::max(open.bottom, close.bottom)};
  const int apart = std::max(std::abs(close.left - open.left), std::abs(close.top - open.top));
  int worst_end = 0;
  if (streak.empty()) {
    fail("no streak");
  } else {
    worst_end = std::max(
        {std::abs(streak.left - reference.left), std::abs(streak.top - reference.top),
         std::abs(streak.right - reference.right), std::abs(streak.bottom - reference.bottom)});
    if (worst_end > end_px) fail("the streak's ends are off the shutter's poses");
  }
  if (apart < 4 * end_px)
    fail("the ball moves too little over the shutter to tell a streak from a ball");

  // The light: blurred and sRGB-averaged against the unblurred frame.
  const double light = total_light(unblurred);
  if (light <= 0) {
    std::cout << "blur_check: " << argv[2] << " is black: FAIL\n";
    return 1;
  }
  double bx, by, ux, uy;
  centroid(blurred, bx, by);
  centroid(unblurred, ux, uy);
  const double centre_off = std::hypot(bx - ux, by - uy);
  if (centre_off > centre_px)
    fail("the blurred frame's light is not centred on the unblurred ball");
  const double ratio = total_light(blurred) / light;
  const double srgb_ratio = total_light(srgb_mean) / light;
  if (std::fabs(ratio - 1) > light_tolerance)
    fail("the blurred frame's light differs from the unblurred frame's");
  const bool srgb_caught = std::fabs(srgb_ratio - 1) > light_tolerance;
  if (!srgb_caught) fail("the sRGB-averaged frame passes the light check");
  if (1 - srgb_ratio < min_loss || 1 - srgb_ratio > max_loss) {
    fail("the sRGB-averaged frame's loss is outside the expected band");
  }

  std::printf(
      "blur_check: streak %s, shutter's poses %s (%d px apart): ends within %d px (at most %d); "
      "its centroid %.3f px from the unblurred ball's (at most %g); "
      "light blurred/unblurred %.4f (within %g %%); sRGB-averaged/unblurred %.4f, loses %.1f %% "
      "(%s the light check; expected %g to %g %%)%s\n",
      streak.empty() ? "none" : describe(streak).c_str(), describe(reference).c_str(), apart,
      worst_end, end_px, centre_off, centre_px, ratio, light_tolerance * 100, srgb_ratio,
      (1 - srgb_ratio) * 100, srgb_caught ? "fails" : "PASSES", min_loss * 100, max_loss * 100,
      ok ? ": ok" : (": FAIL" + problems).c_str());
  return ok ? 0 : 1;
}
