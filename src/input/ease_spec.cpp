// --ease SPEC as typed: a CSS timing keyword or cubic-bezier(...).
#include "keyframe/input/ease_spec.hpp"

#include <string>

#include "keyframe/base/number_format.hpp"
#include "keyframe/input/ease_table.hpp"
#include "line_parser.hpp"

namespace keyframe {

namespace {

std::string trim(std::string_view s) {
  const auto first = s.find_first_not_of(" \t");
  if (first == std::string_view::npos) return {};
  const auto last = s.find_last_not_of(" \t");
  return std::string(s.substr(first, last - first + 1));
}

EaseSpec cubic_bezier(double x1, double y1, double x2, double y2) {
  return EaseSpec{false, x1, y1, x2, y2};
}

}  // namespace

std::optional<EaseSpec> parse_ease_spec(std::string_view spec, std::string& error) {
  const std::string s = trim(spec);
  // The CSS Easing keywords, with their CSS control points.
  if (s == "linear") return EaseSpec{};
  if (s == "ease") return cubic_bezier(0.25, 0.1, 0.25, 1.0);
  if (s == "ease-in") return cubic_bezier(0.42, 0.0, 1.0, 1.0);
  if (s == "ease-out") return cubic_bezier(0.0, 0.0, 0.58, 1.0);
  if (s == "ease-in-out") return cubic_bezier(0.42, 0.0, 0.58, 1.0);
  const std::string prefix = "cubic-bezier(";
  if (s.compare(0, prefix.size(), prefix) == 0 && s.back() == ')') {
    const std::string inside = s.substr(prefix.size(), s.size() - prefix.size() - 1);
    static const char* const kNames[4] = {"x1", "y1", "x2", "y2"};
    static const internal::LineFormat kFormat{4, kNames, "x1, y1, x2, y2", "cubic-bezier(...)"};
    double v[4];
    std::uint32_t columns[4];
    Diagnostics diagnostics("--ease");
    if (!internal::parse_record(inside, 1, kFormat, v, columns, diagnostics)) {
      error = diagnostics.items().empty() ? "cubic-bezier() needs 4 numbers: x1, y1, x2, y2"
                                          : diagnostics.items().front().message;
      return std::nullopt;
    }
    for (int i : {0, 2}) {
      if (v[i] < 0 || v[i] > 1) {
        error = std::string(kNames[i]) + " is " + message_number(v[i]) +
                ", but x1 and x2 must be in [0, 1] (x must increase with time)";
        return std::nullopt;
      }
    }
    for (int i : {1, 3}) {
      if (v[i] < kEaseLowestY || v[i] > kEaseHighestY) {
        error = std::string(kNames[i]) + " is " + message_number(v[i]) +
                ", but y1 and y2 must be in [-1, 2] (an ease may overshoot by one segment at most)";
        return std::nullopt;
      }
    }
    return cubic_bezier(v[0], v[1], v[2], v[3]);
  }
  error = "unknown timing '" + s +
          "': expected linear, ease, ease-in, ease-out, ease-in-out, cubic-bezier(x1, y1, x2, "
          "y2) or table:FILE";
  return std::nullopt;
}

std::optional<std::string> ease_table_path(std::string_view spec) {
  constexpr std::string_view prefix = "table:";
  if (spec.substr(0, prefix.size()) != prefix) return std::nullopt;
  return std::string(spec.substr(prefix.size()));
}

}  // namespace keyframe
