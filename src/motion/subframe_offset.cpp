// Motion blur: the sub-frames' sub-pixel offsets.
#include "keyframe/motion/subframe_offset.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <numeric>
#include <stdexcept>
#include <string>

#include "keyframe/motion/motion_blur.hpp"

namespace keyframe {

namespace {

struct Lattice {
  int generator = 0;  // g; 0 for N = 1, whose one point is 0
  int step = 1;       // c, from one sub-frame's point to the next's
  int rows = 1;       // gcd(g, N): how many points share a row
};

// A lattice's smallest distance between two of its points is that of point 0 to the
// nearest other one (the lattice is a group): squared, on the N x N torus.
int nearest_distance2(int n, int generator) {
  int nearest = std::numeric_limits<int>::max();
  for (int j = 1; j < n; ++j) {
    const int row = j * generator % n;
    const int dx = std::min(j, n - j), dy = std::min(row, n - row);
    nearest = std::min(nearest, dx * dx + dy * dy);
  }
  return nearest;
}

int best_generator(int n) {
  int best = 0, best_distance2 = 0;
  for (int g = 1; g < n; ++g) {
    const int distance2 = nearest_distance2(n, g);
    if (distance2 > best_distance2) {  // not >=: of equals, the smaller g
      best = g;
      best_distance2 = distance2;
    }
  }
  return best;
}

// The multiples of 1 / phi modulo 1 are the most evenly spread of all such sequences
// (the three-distance theorem), so steps of about N / phi send consecutive sub-frames
// far apart across the pixel.
int time_step(int n) {
  if (n <= 2) return 1;
  const double golden = n * 2 / (1 + std::sqrt(5.0));  // N / phi
  int best = 1;
  for (int c = 2; c < n; ++c) {
    if (std::gcd(c, n) == 1 && std::fabs(c - golden) < std::fabs(best - golden)) best = c;
  }
  return best;
}

// Every N's lattice, worked out once: the search is N^2 steps an N.
const Lattice& lattice(int n) {
  static const std::array<Lattice, kMaxSubframes + 1> lattices = [] {
    std::array<Lattice, kMaxSubframes + 1> all{};
    for (int m = 1; m <= kMaxSubframes; ++m) {
      const int g = best_generator(m);
      all[m] = {g, time_step(m), std::gcd(g, m)};
    }
    return all;
  }();
  return lattices[n];
}

}  // namespace

PixelOffset subframe_offset(int subframes, int subframe) {
  if (subframes < 1 || subframes > kMaxSubframes || subframe < 0 || subframe >= subframes) {
    throw std::logic_error("internal error: no sub-pixel offset for sub-frame " +
                           std::to_string(subframe) + " of " + std::to_string(subframes));
  }
  const int n = subframes;
  const Lattice& l = lattice(n);
  const int j = subframe * l.step % n;
  const int row = j * l.generator % n;
  return {(j + 0.5) / n - 0.5, (row + 0.5 * l.rows) / n - 0.5};
}

}  // namespace keyframe
