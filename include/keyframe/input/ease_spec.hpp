// --ease SPEC as typed: the CSS keywords and cubic-bezier(...). motion/easing.hpp's
// make_ease() makes the timing curve of it.
#pragma once

#include <optional>
#include <string>
#include <string_view>

namespace keyframe {

// linear, or the CSS cubic-bezier(x1, y1, x2, y2) with x1, x2 in [0, 1] and y1, y2 in
// [kEaseLowestY, kEaseHighestY] (input/ease_table.hpp).
struct EaseSpec {
  bool linear = true;
  double x1 = 0, y1 = 0, x2 = 1, y2 = 1;
};

// "linear", "ease", "ease-in", "ease-out", "ease-in-out" (as CSS defines them) and
// "cubic-bezier(x1, y1, x2, y2)". On a bad spec returns nothing and sets `error` to a
// message naming what was expected. (table:FILE is ease_table_path's.)
std::optional<EaseSpec> parse_ease_spec(std::string_view spec, std::string& error);

// The FILE of "table:FILE" ("table:" exactly, in lower case; FILE as given, even
// empty), whose table input/ease_table.hpp parses; nothing for any other spec.
std::optional<std::string> ease_table_path(std::string_view spec);

}  // namespace keyframe
