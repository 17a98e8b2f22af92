// matte_compare A.png B.png [MAX_CENTROID_PX MAX_HEIGHT_FRACTION]
// matte_compare --expect X Y HEIGHT A.png [MAX_CENTROID_PX MAX_HEIGHT_FRACTION]
// matte_compare --expect-scene FRAME.pov A.png [MAX_CENTROID_PX MAX_HEIGHT_FRACTION]
//
// Measures the object in two images of the same size and fails unless their
// centroids are within MAX_CENTROID_PX (default 1) of each other and their heights
// within MAX_HEIGHT_FRACTION (default 0.03) of A's. With --expect, measures A alone
// against a centroid (X, Y) and a height HEIGHT worked out elsewhere, in pixels. With
// --expect-scene, against the silhouette of the sphere of KF_Object_Radius about
// KF_Position seen through FRAME's camera (KF_Camera_Location, _Look_At, _Sky and
// _Angle, as POV-Ray builds it, with A's aspect ratio): the projection is worked out
// here, from the frame's numbers alone.
//
// What is the object: in an image with alpha (the viewer's --background transparent
// matte), its alpha; in one without (POV-Ray's render of tests/view/ball.inc, a white
// ball on black), its luminance in linear light. Either is read as the share of the
// pixel the object covers, so that an antialiased edge counts for what it covers.
//
// The measures, in pixels, x to the right and y down from the image's top left
// corner, a pixel's centre at (x + 0.5, y + 0.5):
//   - the centroid, the coverage-weighted mean of the pixel centres;
//   - the height, 4 sqrt(var y) + 1/12 of the coverage: a sphere projects to an
//     ellipse, and a uniform ellipse's vertical extent is 4 times the standard deviation
//     of its y, tilted or not. It is a sub-pixel measure, where the rows spanned would
//     move in whole pixels; the 1/12 is the variance within each pixel's own height,
//     which the pixel centres leave out. The rows spanned (coverage over 0.5) are
//     printed beside it.
// Each image must hold the object, and no object pixel on its outermost rows and
// columns: an object cut by the border would be measured short.
//
// Prints both measures and the differences, then ": ok" (exit 0) or ": FAIL" (exit 1);
// 1 too for an image that cannot be read or holds no whole object, 2 on bad usage.
#include <png.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <iomanip>
#include <iostream>
#include <string>
#include <vector>

#include "checker.hpp"
#include "scene_text.hpp"

namespace {

struct Coverage {
  int width = 0, height = 0;
  bool alpha = false;         // read from the alpha channel, not the luminance
  std::vector<double> value;  // 0 .. 1 a pixel, row by row from the top
};

// Any PNG (grey, palette, 8 or 16 bits) read through libpng's simplified API as 16-bit
// linear RGBA, or exit 1 naming the file. Linear, since a pixel's share of the object
// is linear light: POV-Ray writes an antialiased edge's value sRGB-encoded (0.5 covered
// as 0.74), and read as it is, the edge would count for too much (the ball 1 % higher
// at 30 px). Alpha is linear as stored; libpng premultiplies the colours by it, which
// leaves an opaque image's as they are.
Coverage read_coverage(const char* path) {
  png_image image;
  std::memset(&image, 0, sizeof image);
  image.version = PNG_IMAGE_VERSION;
  if (!png_image_begin_read_from_file(&image, path)) {
    std::cerr << "matte_compare: cannot read " << path << ": " << image.message << "\n";
    std::exit(1);
  }
  Coverage coverage;
  coverage.alpha = (image.format & PNG_FORMAT_FLAG_ALPHA) != 0;
  coverage.width = static_cast<int>(image.width);
  coverage.height = static_cast<int>(image.height);
  image.format = PNG_FORMAT_LINEAR_RGB_ALPHA;
  std::vector<png_uint_16> pixels(PNG_IMAGE_SIZE(image) / sizeof(png_uint_16));
  if (!png_image_finish_read(&image, nullptr, pixels.data(), 0, nullptr)) {
    std::cerr << "matte_compare: cannot read " << path << ": " << image.message << "\n";
    png_image_free(&image);
    std::exit(1);
  }
  coverage.value.resize(pixels.size() / 4);
  for (std::size_t i = 0; i < coverage.value.size(); ++i) {
    const png_uint_16* p = &pixels[i * 4];
    coverage.value[i] =
        coverage.alpha ? p[3] / 65535.0 : (0.2126 * p[0] + 0.7152 * p[1] + 0.0722 * p[2]) / 65535.0;
  }
  return coverage;
}

struct Measure {
  double x = 0, y = 0, height = 0, area = 0;
  int top = 0, bottom = 0;  // the rows with coverage over 0.5
};

Measure measure(const char* path, const Coverage& image) {
  double sum = 0, sum_x = 0, sum_y = 0, sum_yy = 0;
  int top = image.height, bottom = -1, left = image.width, right = -1;
  for (int y = 0; y < image.height; ++y) {
    for (int x = 0; x < image.width; ++x) {
      const double w =
          image.value[static_cast<std::size_t>(y) * static_cast<std::size_t>(image.width) +
                      static_cast<std::size_t>(x)];
      if (w <= 0) continue;
      const double cx = x + 0.5, cy = y + 0.5;
      sum += w;
      sum_x += w * cx;
      sum_y += w * cy;
      sum_yy += w * cy * cy;
      if (w > 0.5) {
        top = std::min(top, y);
        bottom = std::max(bottom, y);
        left = std::min(left, x);
        right = std::max(right, x);
      }
    }
  }
  const auto source = [&] { return image.alpha ? "alpha" : "luminance"; };
  if (bottom < 0) {
    std::cerr << "matte_compare: " << path << ": no object (no pixel of " << source()
              << " over 0.5)\n";
    std::exit(1);
  }
  if (top == 0 || left == 0 || bottom == image.height - 1 || right == image.width - 1) {
    std::cerr << "matte_compare: " << path << ": the object touches the border (rows " << top
              << ".." << bottom << ", columns " << left << ".." << right << " of " << image.width
              << "x" << image.height << "): it would be measured short\n";
    std::exit(1);
  }
  Measure m;
  m.area = sum;
  m.x = sum_x / sum;
  m.y = sum_y / sum;
  const double variance = std::max(0.0, sum_yy / sum - m.y * m.y) + 1.0 / 12;
  m.height = 4 * std::sqrt(variance);
  m.top = top;
  m.bottom = bottom;
  return m;
}

struct Vec {
  double x, y, z;
};
Vec operator-(Vec a, Vec b) { return {a.x - b.x, a.y - b.y, a.z - b.z}; }
double dot(Vec a, Vec b) { return a.x * b.x + a.y * b.y + a.z * b.z; }
Vec cross(Vec a, Vec b) {
  return {a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x};
}
Vec unit(Vec a) {
  const double length = std::sqrt(dot(a, a));
  return {a.x / length, a.y / length, a.z / length};
}

// The silhouette of the frame's ball in an image of width x height. POV-Ray's camera
// with look_at: direction d = look_at - location, right = sky x d, up = d x right (its
// own left-handed cross products), and `angle` the horizontal field of view; square
// pixels. A sphere seen from outside is a cone of half angle a, sin a = r / |c| for
// the centre c; on the image plane at distance 1 the points q = (u, v, 1) on it are
// those with (q.c)^2 = |q|^2 cos^2 a for the unit c, a conic q^T M q = 0 with
// M = c c^T - cos^2 a I. An ellipse: its centre (the centroid of its area) solves
// M2 x0 = -m (M2 the upper 2x2 of M, m the rest of its last column), and its half
// extent in v is sqrt(-Q(x0) (M2^-1)_vv), Q(x0) = m . x0 + M_33.
Measure expected_from_scene(const keyframe::test::Checker& checker, const char* path, int width,
                            int height) {
  const auto declared = keyframe::test::read_declarations(path);
  const auto vec = [&](const char* name, std::size_t count) {
    const auto found = declared.find(name);
    if (found == declared.end() || found->second.size() != count) {
      std::cerr << checker.name << ": " << path << " declares no " << name << " of " << count
                << " numbers\n";
      std::exit(1);
    }
    return found->second;
  };
  const auto point = [&](const char* name) {
    const std::vector<double> v = vec(name, 3);
    return Vec{v[0], v[1], v[2]};
  };
  const Vec location = point("KF_Camera_Location");
  const Vec direction = unit(point("KF_Camera_Look_At") - location);
  const Vec right = unit(cross(point("KF_Camera_Sky"), direction));
  const Vec up = cross(direction, right);
  const double half_angle = vec("KF_Camera_Angle", 1)[0] * 3.14159265358979323846 / 360;
  const double radius = vec("KF_Object_Radius", 1)[0];
  const Vec centre = point("KF_Position") - location;
  const double distance = std::sqrt(dot(centre, centre));
  if (!(distance > radius)) {
    std::cerr << checker.name << ": " << path << ": the camera is inside the ball\n";
    std::exit(1);
  }
  const double c[3] = {dot(centre, right) / distance, dot(centre, up) / distance,
                       dot(centre, direction) / distance};
  const double k = 1 - radius * radius / (distance * distance);  // cos^2 a
  const double a = c[0] * c[0] - k, b = c[0] * c[1], d = c[1] * c[1] - k;
  const double det = a * d - b * b;
  const double m0 = c[0] * c[2], m1 = c[1] * c[2];
  const double u0 = -(d * m0 - b * m1) / det, v0 = -(a * m1 - b * m0) / det;
  const double q0 = m0 * u0 + m1 * v0 + c[2] * c[2] - k;
  const double half_v = std::sqrt(-q0 * a / det);
  // Pixels per unit of the image plane at distance 1: the width spans 2 tan(angle / 2).
  const double scale = width / (2 * std::tan(half_angle));
  Measure m;
  m.x = width / 2.0 + scale * u0;
  m.y = height / 2.0 - scale * v0;
  m.height = 2 * scale * half_v;
  return m;
}

void print(const char* label, const Measure& m) {
  std::cout << label << ": centroid (" << m.x << ", " << m.y << ") px, height " << m.height
            << " px (rows " << m.top << ".." << m.bottom << ": " << m.bottom - m.top + 1
            << "), area " << m.area << " px\n";
}

}  // namespace

int main(int argc, char** argv) {
  const keyframe::test::Checker checker{
      "matte_compare",
      "A.png B.png [MAX_CENTROID_PX MAX_HEIGHT_FRACTION]\n"
      "       matte_compare --expect X Y HEIGHT A.png [MAX_CENTROID_PX MAX_HEIGHT_FRACTION]\n"
      "       matte_compare --expect-scene FRAME.pov A.png [MAX_CENTROID_PX MAX_HEIGHT_FRACTION]"};
  const std::string mode = argc > 1 ? argv[1] : "";
  const bool scene = mode == "--expect-scene";
  const bool expect = scene || mode == "--expect";
  const int images = expect ? 1 : 2;
  const int first = scene ? 3 : expect ? 5 : 1;  // the first image's argument
  checker.expect_arguments(argc, {first - 1 + images, first - 1 + images + 2});
  const bool limits_given = argc - 1 == first - 1 + images + 2;
  const double max_px = limits_given ? checker.number(argv[first + images], "MAX_CENTROID_PX") : 1;
  const double max_fraction =
      limits_given ? checker.number(argv[first + images + 1], "MAX_HEIGHT_FRACTION") : 0.03;
  std::cout << std::fixed << std::setprecision(3);

  const Coverage a = read_coverage(argv[first]);
  const Measure ma = measure(argv[first], a);
  Measure mb;
  std::string what;
  if (scene) {
    mb = expected_from_scene(checker, argv[2], a.width, a.height);
  } else if (expect) {
    mb.x = checker.number(argv[2], "X");
    mb.y = checker.number(argv[3], "Y");
    mb.height = checker.number(argv[4], "HEIGHT");
    if (!(mb.height > 0)) checker.refuse("HEIGHT", argv[4], "not greater than 0");
  }
  if (expect) {
    print(argv[first], ma);
    std::cout << "expected: centroid (" << mb.x << ", " << mb.y << ") px, height " << mb.height
              << " px\n";
    what = "from the expected";
  } else {
    const Coverage b = read_coverage(argv[2]);
    if (b.width != a.width || b.height != a.height) {
      std::cerr << "matte_compare: " << argv[1] << " is " << a.width << "x" << a.height << ", "
                << argv[2] << " " << b.width << "x" << b.height << ": not the same size\n";
      return 1;
    }
    mb = measure(argv[2], b);
    print(argv[1], ma);
    print(argv[2], mb);
    what = "apart";
  }
  const double apart = std::hypot(mb.x - ma.x, mb.y - ma.y);
  const double reference = expect ? mb.height : ma.height;
  const double share = std::fabs(mb.height - ma.height) / reference;
  const bool ok = apart <= max_px && share <= max_fraction;
  std::cout << "centroids " << apart << " px " << what << " (at most " << max_px
            << "), heights differ by " << std::setprecision(2) << 100 * share << " % (at most "
            << 100 * max_fraction << " %)" << (ok ? ": ok" : ": FAIL") << "\n";
  return ok ? 0 : 1;
}
