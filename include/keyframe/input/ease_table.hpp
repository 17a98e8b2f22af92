// Timing tables (--ease table:FILE), as written: the points of a t -> u mapping that
// motion/easing.hpp's Ease::monotone_table() interpolates.
#pragma once

#include <optional>
#include <string_view>
#include <vector>

#include "keyframe/base/diagnostics.hpp"

namespace keyframe {

// The range of y a timing curve may reach: an overshoot of up to one whole segment
// either way. Beyond it no ease is meant, and the curves extrapolated that far would
// leave the scene (and, far enough, overflow).
constexpr double kEaseLowestY = -1;
constexpr double kEaseHighestY = 2;

// The points of a table, checked: x strictly increasing from 0 to 1, y from 0 to 1
// and within [kEaseLowestY, kEaseHighestY].
struct EaseTable {
  std::vector<double> x, y;
};

// A table file: lines "x y" (or "x, y"), '#' comments, from 0 0 to 1 1, x strictly
// increasing. Errors go to `diagnostics` with their line and column.
std::optional<EaseTable> parse_ease_table(std::string_view text, Diagnostics& diagnostics);

}  // namespace keyframe
