// Timing tables (--ease table:FILE): read and checked like the keyframes.
#include "keyframe/input/ease_table.hpp"

#include <string>
#include <utility>

#include "keyframe/base/number_format.hpp"
#include "line_parser.hpp"

namespace keyframe {

std::optional<EaseTable> parse_ease_table(std::string_view text, Diagnostics& diagnostics) {
  static const char* const kNames[2] = {"x", "y"};
  static const internal::LineFormat kFormat{2, kNames, "x, y", "a table line"};
  std::vector<double> xs, ys;
  std::vector<std::uint32_t> lines;
  const std::size_t errors_before = diagnostics.error_count();
  if (!internal::check_encoding(text, diagnostics)) return std::nullopt;
  internal::for_each_line(text, [&](std::string_view line, std::uint32_t line_number) {
    double v[2];
    std::uint32_t columns[2];
    if (internal::parse_record(line, line_number, kFormat, v, columns, diagnostics)) {
      if (!xs.empty() && !(v[0] > xs.back())) {
        diagnostics.error({line_number, columns[0]},
                          "x " + message_number(v[0]) + " is not after the x " +
                              message_number(xs.back()) + " on line " +
                              std::to_string(lines.back()) + ": x must increase");
      }
      if (v[1] < kEaseLowestY || v[1] > kEaseHighestY) {
        diagnostics.error({line_number, columns[1]},
                          "y " + message_number(v[1]) +
                              " is outside [-1, 2]: an ease may overshoot by one segment at most");
      }
      xs.push_back(v[0]);
      ys.push_back(v[1]);
      lines.push_back(line_number);
    }
    return diagnostics.error_count() - errors_before < internal::kMaxErrors;
  });
  if (diagnostics.error_count() > errors_before) return std::nullopt;
  if (xs.size() < 2) {
    diagnostics.error({1, 1},
                      "a timing table needs at least two lines, '0 0' first and '1 1' last");
    return std::nullopt;
  }
  if (xs.front() != 0 || ys.front() != 0) {
    diagnostics.error({lines.front(), 1}, "the first line of a timing table must be '0 0'");
  }
  if (xs.back() != 1 || ys.back() != 1) {
    diagnostics.error({lines.back(), 1}, "the last line of a timing table must be '1 1'");
  }
  if (diagnostics.error_count() > errors_before) return std::nullopt;
  return EaseTable{std::move(xs), std::move(ys)};
}

}  // namespace keyframe
