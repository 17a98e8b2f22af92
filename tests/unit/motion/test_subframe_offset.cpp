// The sub-frames' sub-pixel offsets (subframe_offset.hpp), for every N the blur allows:
// inside the pixel, centred, N-rooks, as far apart as a rank-1 lattice can be (found
// here by trying every lattice, the distances taken over every pair of points), and not
// a ramp in time.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>
#include <stdexcept>
#include <utility>
#include <vector>

#include "keyframe/motion/motion_blur.hpp"
#include "keyframe/motion/subframe_offset.hpp"

namespace keyframe {
namespace {

// Offsets are sums of a few multiples of 1/N <= 1: 1e-12 px is thousands of ulps.
constexpr double kPixelTolerance = 1e-12;  // px

std::vector<PixelOffset> offsets(int n) {
  std::vector<PixelOffset> all;
  for (int k = 0; k < n; ++k) all.push_back(subframe_offset(n, k));
  return all;
}

// The column (0 .. N-1) of the pixel's N that x falls in.
int column(int n, double x) { return static_cast<int>(std::floor((x + 0.5) * n)); }

// The smallest distance between two of the points, on the torus of side 1 (a pixel, its
// sides wrapped), over every pair.
double smallest_torus_distance(const std::vector<PixelOffset>& points) {
  const auto wrapped = [](double d) {
    d = std::fabs(d - std::floor(d));  // in [0, 1)
    return std::min(d, 1 - d);
  };
  double smallest = std::numeric_limits<double>::infinity();
  for (std::size_t a = 0; a < points.size(); ++a) {
    for (std::size_t b = a + 1; b < points.size(); ++b) {
      smallest = std::min(smallest, std::hypot(wrapped(points[a].x - points[b].x),
                                               wrapped(points[a].y - points[b].y)));
    }
  }
  return smallest;
}

// The generator, read back from the offsets: the point of column 1 is g rows (mod N)
// above that of column 0.
int generator_of(int n, const std::vector<PixelOffset>& points) {
  double y0 = 0, y1 = 0;
  for (const PixelOffset& o : points) {
    if (column(n, o.x) == 0) y0 = o.y;
    if (column(n, o.x) == 1) y1 = o.y;
  }
  return (static_cast<int>(std::lround((y1 - y0) * n)) % n + n) % n;
}

// Point j of the lattice of generator g: (j / N, (j g mod N) / N).
std::vector<PixelOffset> lattice(int n, int g) {
  std::vector<PixelOffset> points;
  for (int j = 0; j < n; ++j) points.push_back({double(j) / n, double(j * g % n) / n});
  return points;
}

TEST(SubframeOffset, IsInsideThePixel) {
  for (int n = 1; n <= kMaxSubframes; ++n) {
    for (int k = 0; k < n; ++k) {
      const PixelOffset o = subframe_offset(n, k);
      EXPECT_GT(o.x, -0.5) << "N " << n << " k " << k;
      EXPECT_LT(o.x, 0.5) << "N " << n << " k " << k;
      EXPECT_GT(o.y, -0.5) << "N " << n << " k " << k;
      EXPECT_LT(o.y, 0.5) << "N " << n << " k " << k;
    }
  }
}

// The averaged frame is not shifted against an unblurred one.
TEST(SubframeOffset, AveragesToThePixelsCentre) {
  for (int n = 1; n <= kMaxSubframes; ++n) {
    double x = 0, y = 0;
    for (const PixelOffset& o : offsets(n)) {
      x += o.x;
      y += o.y;
    }
    EXPECT_NEAR(x / n, 0, kPixelTolerance) << "N " << n;
    EXPECT_NEAR(y / n, 0, kPixelTolerance) << "N " << n;
  }
}

TEST(SubframeOffset, TakesEachColumnOnceAtItsCentre) {
  for (int n = 1; n <= kMaxSubframes; ++n) {
    std::vector<int> taken(n, 0);
    for (const PixelOffset& o : offsets(n)) {
      const int c = column(n, o.x);
      ASSERT_GE(c, 0) << "N " << n;
      ASSERT_LT(c, n) << "N " << n;
      ++taken[c];
      EXPECT_NEAR((o.x + 0.5) * n - c, 0.5, n * kPixelTolerance) << "N " << n << " column " << c;
    }
    EXPECT_EQ(std::count(taken.begin(), taken.end(), 1), n) << "N " << n << ": not N rooks";
  }
}

TEST(SubframeOffset, IsTheRank1LatticeWhosePointsAreFarthestApart) {
  for (int n = 2; n <= kMaxSubframes; ++n) {
    double best = 0;
    int first_best = 0;
    for (int g = 1; g < n; ++g) {
      const double d = smallest_torus_distance(lattice(n, g));
      if (d > best + kPixelTolerance) {  // of equals (g and N - g always are), the first
        best = d;
        first_best = g;
      }
    }
    const std::vector<PixelOffset> points = offsets(n);
    EXPECT_NEAR(smallest_torus_distance(points), best, kPixelTolerance) << "N " << n;
    EXPECT_EQ(generator_of(n, points), first_best)
        << "N " << n << ": not the smallest of the best generators";
  }
}

TEST(SubframeOffset, GeneratorsOfPowersOfTwo) {
  // The N the documentation names.
  for (const auto& [n, g] : {std::pair{4, 2}, {8, 3}, {16, 4}, {32, 7}, {64, 28}}) {
    EXPECT_EQ(generator_of(n, offsets(n)), g) << "N " << n;
  }
}

// Sub-frames are in time order: consecutive ones step across the pixel by the c
// coprime to N nearest N / phi, so that x is no ramp in time.
TEST(SubframeOffset, StepsAcrossThePixelByTheGoldenRatioNotInTimeOrder) {
  const double phi = (1 + std::sqrt(5.0)) / 2;
  for (int n = 1; n <= kMaxSubframes; ++n) {
    int c = 1;
    for (int candidate = 1; candidate < n; ++candidate) {
      if (std::gcd(candidate, n) != 1) continue;
      if (std::fabs(candidate - n / phi) < std::fabs(c - n / phi)) c = candidate;
    }
    const std::vector<PixelOffset> points = offsets(n);
    for (int k = 0; k < n; ++k) EXPECT_EQ(column(n, points[k].x), k * c % n) << "N " << n;
    if (n < 3) continue;
    bool up = false, down = false;
    for (int k = 1; k < n; ++k) (points[k].x > points[k - 1].x ? up : down) = true;
    EXPECT_TRUE(up && down) << "N " << n << ": x is monotonic in time";
  }
}

TEST(SubframeOffset, EightSubframes) {
  const PixelOffset expected[8] = {{-0.4375, -0.4375}, {0.1875, 0.4375},  {-0.1875, 0.3125},
                                   {0.4375, 0.1875},   {0.0625, 0.0625},  {-0.3125, -0.0625},
                                   {0.3125, -0.1875},  {-0.0625, -0.3125}};
  for (int k = 0; k < 8; ++k) {
    const PixelOffset o = subframe_offset(8, k);
    EXPECT_EQ(o.x, expected[k].x) << "k " << k;  // exact: eighths and sixteenths
    EXPECT_EQ(o.y, expected[k].y) << "k " << k;
  }
}

TEST(SubframeOffset, OneSubframeIsThePixelsCentre) {
  const PixelOffset o = subframe_offset(1, 0);
  EXPECT_EQ(o.x, 0);
  EXPECT_EQ(o.y, 0);
}

TEST(SubframeOffset, OutsideTheBlursRangeIsAnInternalError) {
  EXPECT_THROW(subframe_offset(0, 0), std::logic_error);
  EXPECT_THROW(subframe_offset(kMaxSubframes + 1, 0), std::logic_error);
  EXPECT_THROW(subframe_offset(8, 8), std::logic_error);
  EXPECT_THROW(subframe_offset(8, -1), std::logic_error);
}

}  // namespace
}  // namespace keyframe
