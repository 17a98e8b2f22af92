// Motion blur: each sub-frame's sub-pixel camera offset.
//
// The N sub-frames of a blurred frame are averaged (motion_blur.hpp). Rendered without
// antialiasing, each samples every pixel once; if each samples it at another place, their
// mean is an antialiased frame at no cost beyond the blur's own. Sub-frame k's camera is
// shifted by subframe_offset(N, k) pixels, a pattern that is
//
// - stratified: a rank-1 lattice, point j of N at (j, j g mod N) on an N x N grid of the
//   pixel, with the generator g that keeps its points farthest apart (the largest
//   smallest distance on the torus, ties: the smallest g). Its x is an N-rooks pattern,
//   one point in each of N columns, whatever g;
// - centred: x = (j + 1/2) / N - 1/2 and y = ((j g mod N) + d / 2) / N - 1/2, with
//   d = gcd(g, N) (y takes N / d rows, each d times: d / 2 is their centre), so the mean
//   of each coordinate over the N sub-frames is exactly 0 and the averaged frame is not
//   shifted against an unblurred one;
// - decorrelated from time: sub-frame k takes point j = k c mod N, with c coprime to N
//   (every point once) and nearest N / phi (ties: the smallest; c = 1 for N <= 2). With
//   c = 1 the offset would be a ramp across the shutter, and an object moving along x
//   would have its streak stretched or shortened by up to a pixel; golden-ratio steps
//   spread any run of consecutive sub-frames evenly across the pixel instead.
//
// For N = 8: g = 3, c = 5, offsets (-0.4375, -0.4375), (0.1875, 0.4375), (-0.1875, 0.3125),
// (0.4375, 0.1875), (0.0625, 0.0625), (-0.3125, -0.0625), (0.3125, -0.1875),
// (-0.0625, -0.3125).
#pragma once

namespace keyframe {

// Where a sub-frame samples its pixels, from their centres, in pixels: x along the
// camera's right, y along its up; each in (-0.5, 0.5).
struct PixelOffset {
  double x = 0, y = 0;
};

// Sub-frame `subframe` (0 .. subframes - 1) of `subframes` (1 .. kMaxSubframes,
// motion_blur.hpp): the pattern above. Outside those ranges: std::logic_error.
PixelOffset subframe_offset(int subframes, int subframe);

}  // namespace keyframe
