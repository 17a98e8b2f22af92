// Parsing stage: text -> RawKeyframes. Knows the syntax only; what the numbers must
// satisfy is validate.cpp's business.
#include <charconv>
#include <cmath>
#include <string>

#include "keyframe/raw_keyframes.hpp"

namespace keyframe {

const char* field_name(int field) {
  static const char* const kNames[kFieldCount] = {"t", "x", "y", "z", "xa", "ya", "za", "theta"};
  return field >= 0 && field < kFieldCount ? kNames[field] : "?";
}

namespace {

constexpr const char* kLineForm = "t, x, y, z, xa, ya, za, theta";
// A file that is wrong on every line would otherwise bury the first message.
constexpr std::size_t kMaxErrors = 50;

bool is_space(char c) { return c == ' ' || c == '\t' || c == '\r' || c == '\v' || c == '\f'; }
bool ends_token(char c) { return is_space(c) || c == ',' || c == '#'; }

enum class NumberStatus { ok, not_a_number, not_finite, out_of_range };

NumberStatus parse_number(std::string_view token, double& value) {
  std::string_view digits = token;
  // from_chars takes no leading '+', which people write ("+1.5"); "+-1" stays an error.
  if (!digits.empty() && digits.front() == '+') {
    digits.remove_prefix(1);
    if (digits.empty() || digits.front() == '+' || digits.front() == '-') {
      return NumberStatus::not_a_number;
    }
  }
  const char* end = digits.data() + digits.size();
  const auto [ptr, ec] = std::from_chars(digits.data(), end, value, std::chars_format::general);
  if (ec == std::errc::result_out_of_range) return NumberStatus::out_of_range;
  if (ec != std::errc() || ptr != end) return NumberStatus::not_a_number;
  if (!std::isfinite(value)) return NumberStatus::not_finite;
  return NumberStatus::ok;
}

class LineParser {
 public:
  LineParser(std::string_view line, std::uint32_t line_number, Diagnostics& diagnostics)
      : line_(line), line_number_(line_number), diagnostics_(diagnostics) {}

  // True when the line held a whole key (written to `key`); blank and comment-only
  // lines and lines with errors give false.
  bool parse(RawKey& key) {
    key.line = line_number_;
    int fields = 0;
    bool after_comma = false;  // the last thing seen was a comma
    std::size_t comma_at = 0;
    std::size_t content_end = 0;  // one past the last non-space byte before any comment
    std::size_t i = 0;
    while (i < line_.size()) {
      const char c = line_[i];
      if (is_space(c)) {
        ++i;
        continue;
      }
      if (c == '#') break;
      if (c == ',') {
        if (fields == 0 || after_comma) {
          error(i, std::string("expected a number for ") + field_name(fields) + " before ','");
          return false;
        }
        after_comma = true;
        comma_at = i;
        content_end = ++i;
        continue;
      }
      std::size_t end = i;
      while (end < line_.size() && !ends_token(line_[end])) ++end;
      const std::string token(line_.substr(i, end - i));
      if (fields == kFieldCount) {
        error(i, std::string("too many fields: a keyframe is ") + kLineForm + ", and " +
                     quote_token(token) + " is a 9th");
        return false;
      }
      if (!number(token, i, fields, key.value[fields])) return false;
      key.column[fields] = column(i);
      ++fields;
      after_comma = false;
      i = content_end = end;
    }
    if (fields == 0) return false;  // blank or comment
    if (fields < kFieldCount) {
      error(content_end, "too few fields: found " + std::to_string(fields) +
                             " numbers, expected 8 (" + kLineForm + "); " + field_name(fields) +
                             " is missing");
      return false;
    }
    if (after_comma) {
      error(comma_at, "stray ',' after the last field (theta)");
      return false;
    }
    return true;
  }

 private:
  std::uint32_t column(std::size_t offset) const { return 1 + static_cast<std::uint32_t>(offset); }
  void error(std::size_t offset, std::string message) {
    diagnostics_.error({line_number_, column(offset)}, std::move(message));
  }

  bool number(const std::string& token, std::size_t offset, int field, double& value) {
    switch (parse_number(token, value)) {
      case NumberStatus::ok:
        return true;
      case NumberStatus::not_a_number:
        error(offset, std::string("expected a number for ") + field_name(field) + ", found " +
                          quote_token(token));
        return false;
      case NumberStatus::not_finite:
        error(offset, std::string(field_name(field)) + " is " + quote_token(token) +
                          ": keyframe values must be finite numbers");
        return false;
      case NumberStatus::out_of_range:
        error(offset, std::string(field_name(field)) + " " + quote_token(token) +
                          " is out of the range of a double (about 1e-308 to 1e308)");
        return false;
    }
    return false;
  }

  std::string_view line_;
  std::uint32_t line_number_;
  Diagnostics& diagnostics_;
};

}  // namespace

RawKeyframes parse_keyframes(std::string_view text, Diagnostics& diagnostics) {
  RawKeyframes raw;
  constexpr std::string_view kByteOrderMark = "\xEF\xBB\xBF";
  if (text.substr(0, kByteOrderMark.size()) == kByteOrderMark) {
    text.remove_prefix(kByteOrderMark.size());
  }
  std::uint32_t line_number = 0;
  std::size_t start = 0;
  while (start < text.size()) {
    ++line_number;
    std::size_t end = text.find('\n', start);
    if (end == std::string_view::npos) end = text.size();
    RawKey key;
    LineParser line(text.substr(start, end - start), line_number, diagnostics);
    if (line.parse(key)) raw.keys.push_back(key);
    if (diagnostics.error_count() >= kMaxErrors) {
      diagnostics.error({line_number, 1}, "too many errors; stopping here");
      break;
    }
    start = end + 1;
  }
  return raw;
}

}  // namespace keyframe
