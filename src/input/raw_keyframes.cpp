// Parsing stage: text -> RawKeyframes. Knows the syntax only; what the numbers must
// satisfy is track_builder.cpp's business.
#include "keyframe/input/raw_keyframes.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <string>

#include "line_parser.hpp"

namespace keyframe {

namespace {
const char* const kKeyFieldNames[kFieldCount] = {"t", "x", "y", "z", "xa", "ya", "za", "theta"};
}  // namespace

const char* field_name(int field) {
  return field >= 0 && field < kFieldCount ? kKeyFieldNames[field] : "?";
}

namespace internal {

namespace {

bool is_space(char c) { return c == ' ' || c == '\t' || c == '\r' || c == '\v' || c == '\f'; }
bool ends_token(char c) { return is_space(c) || c == ',' || c == '#'; }

}  // namespace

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

namespace {

// The length of the UTF-8 sequence starting at text[i], or 0 when it is not one
// (overlong forms, surrogates and code points past U+10FFFF included, as RFC 3629
// forbids them).
std::size_t utf8_sequence_length(std::string_view text, std::size_t i) {
  const auto byte = [&](std::size_t k) { return static_cast<unsigned char>(text[k]); };
  const unsigned char lead = byte(i);
  if (lead < 0x80) return 1;
  std::size_t length = 0;
  unsigned char low = 0x80, high = 0xBF;  // the range of the second byte
  if (lead >= 0xC2 && lead <= 0xDF) {
    length = 2;
  } else if (lead >= 0xE0 && lead <= 0xEF) {
    length = 3;
    if (lead == 0xE0) low = 0xA0;   // overlong
    if (lead == 0xED) high = 0x9F;  // surrogates
  } else if (lead >= 0xF0 && lead <= 0xF4) {
    length = 4;
    if (lead == 0xF0) low = 0x90;   // overlong
    if (lead == 0xF4) high = 0x8F;  // past U+10FFFF
  } else {
    return 0;
  }
  if (i + length > text.size()) return 0;
  if (byte(i + 1) < low || byte(i + 1) > high) return 0;
  for (std::size_t k = 2; k < length; ++k) {
    if (byte(i + k) < 0x80 || byte(i + k) > 0xBF) return 0;
  }
  return length;
}

std::string hex_byte(unsigned char c) {
  static const char kDigits[] = "0123456789ABCDEF";
  return std::string("0x") + kDigits[c >> 4] + kDigits[c & 15];
}

}  // namespace

bool check_line_length(std::string_view line, std::uint32_t line_number, const char* file_kind,
                       Diagnostics& diagnostics) {
  if (line.size() <= kMaxLineBytes) return true;
  diagnostics.error({line_number, 1},
                    "line " + std::to_string(line_number) + " is " + std::to_string(line.size()) +
                        " bytes long, more than the limit of " + std::to_string(kMaxLineBytes) +
                        ": this does not look like " + file_kind);
  return false;
}

// LineParser calls it on the whole line before it reports any error of its own, and on
// the comment of a line it read, so every byte of every line is checked (the numbers
// and separators it read are ASCII by then).
bool check_text_bytes(std::string_view line, std::size_t from, std::uint32_t line_number,
                      Diagnostics& diagnostics) {
  const auto column = [](std::size_t offset) { return 1 + static_cast<std::uint32_t>(offset); };
  for (std::size_t i = from; i < line.size();) {
    const unsigned char c = static_cast<unsigned char>(line[i]);
    if (c - 1u < 0x7Fu) {  // 0x01..0x7F: ASCII other than NUL, the common case
      ++i;
      continue;
    }
    if (c == 0) {
      diagnostics.error({line_number, column(i)},
                        "NUL byte (0x00): expected text; is this a binary file?");
      return false;
    }
    const std::size_t length = utf8_sequence_length(line, i);
    if (length == 0) {
      diagnostics.error({line_number, column(i)},
                        "byte " + hex_byte(c) +
                            " is not UTF-8: expected UTF-8 text (save the file as UTF-8; it "
                            "may be Latin-1 or another legacy encoding)");
      return false;
    }
    i += length;
  }
  return true;
}

namespace {

std::string ordinal(int n) {
  const char* suffix = n % 10 == 1 && n % 100 != 11   ? "st"
                       : n % 10 == 2 && n % 100 != 12 ? "nd"
                       : n % 10 == 3 && n % 100 != 13 ? "rd"
                                                      : "th";
  return std::to_string(n) + suffix;
}

class LineParser {
 public:
  LineParser(std::string_view line, std::uint32_t line_number, const LineFormat& format,
             Diagnostics& diagnostics)
      : line_(line), line_number_(line_number), format_(format), diagnostics_(diagnostics) {}

  bool parse(double* values, std::uint32_t* columns) {
    const int count = format_.field_count;
    int fields = 0;
    bool after_comma = false;  // the last thing seen was a comma
    std::size_t comma_at = 0;
    std::size_t content_end = 0;  // one past the last non-space byte before any comment
    std::size_t comment_at = line_.size();
    std::size_t i = 0;
    while (i < line_.size()) {
      const char c = line_[i];
      if (is_space(c)) {
        ++i;
        continue;
      }
      if (c == '#') {
        comment_at = i;
        break;
      }
      if (c == ',') {
        // A second comma after the last field: there is no next field to name.
        if (fields == count && after_comma) {
          error(comma_at, std::string("stray ',' after the last field (") + name(count - 1) + ")");
          return false;
        }
        if (fields == 0 || after_comma) {
          error(i, std::string("expected a number for ") + name(fields) + " before ','");
          return false;
        }
        after_comma = true;
        comma_at = i;
        content_end = ++i;
        continue;
      }
      std::size_t end = i;
      while (end < line_.size() && !ends_token(line_[end])) ++end;
      const std::string_view token = line_.substr(i, end - i);
      if (fields == count) {
        error(i, std::string("too many fields: ") + format_.record + " is " + format_.form +
                     ", and " + quote_token(std::string(token)) + " is a " + ordinal(count + 1));
        return false;
      }
      if (!number(token, i, fields, values[fields])) return false;
      columns[fields] = column(i);
      ++fields;
      after_comma = false;
      i = content_end = end;
    }
    // What was read is ASCII; the comment is not read, so check it here.
    if (!check_text_bytes(line_, comment_at, line_number_, diagnostics_)) return false;
    if (fields == 0) return false;  // blank or comment
    if (fields < count) {
      error(content_end, "too few fields: found " + std::to_string(fields) + " numbers, expected " +
                             std::to_string(count) + " (" + format_.form + "); " + name(fields) +
                             " is missing");
      return false;
    }
    if (after_comma) {
      error(comma_at, std::string("stray ',' after the last field (") + name(count - 1) + ")");
      return false;
    }
    return true;
  }

 private:
  const char* name(int field) const { return format_.field_names[field]; }
  std::uint32_t column(std::size_t offset) const { return 1 + static_cast<std::uint32_t>(offset); }
  // A line that is not text gets that message instead of the one about its numbers.
  void error(std::size_t offset, std::string message) {
    if (!check_text_bytes(line_, 0, line_number_, diagnostics_)) return;
    diagnostics_.error({line_number_, column(offset)}, std::move(message));
  }

  bool number(std::string_view token_view, std::size_t offset, int field, double& value) {
    const NumberStatus status = parse_number(token_view, value);
    if (status == NumberStatus::ok) return true;
    const std::string token(token_view);  // only for the message
    switch (status) {
      case NumberStatus::ok:
        return true;
      case NumberStatus::not_a_number:
        error(offset, std::string("expected a number for ") + name(field) + ", found " +
                          quote_token(token));
        return false;
      case NumberStatus::not_finite:
        error(offset, std::string(name(field)) + " is " + quote_token(token) +
                          ": keyframe values must be finite numbers");
        return false;
      case NumberStatus::out_of_range:
        error(offset, std::string(name(field)) + " " + quote_token(token) +
                          " is out of the range of a double (about 1e-308 to 1e308)");
        return false;
    }
    return false;
  }

  std::string_view line_;
  std::uint32_t line_number_;
  const LineFormat& format_;
  Diagnostics& diagnostics_;
};

}  // namespace

bool check_encoding(std::string_view text, Diagnostics& diagnostics) {
  const bool utf16 = text.size() >= 2 && ((text[0] == '\xFF' && text[1] == '\xFE') ||
                                          (text[0] == '\xFE' && text[1] == '\xFF'));
  if (utf16) {
    diagnostics.error({1, 1},
                      "the file is UTF-16 text: expected UTF-8 (or ASCII); save it as "
                      "UTF-8");
    return false;
  }
  return true;
}

bool parse_record(std::string_view line, std::uint32_t line_number, const LineFormat& format,
                  double* values, std::uint32_t* columns, Diagnostics& diagnostics) {
  if (!check_line_length(line, line_number, "a text file of numbers", diagnostics)) {
    return false;
  }
  return LineParser(line, line_number, format, diagnostics).parse(values, columns);
}

}  // namespace internal

RawKeyframes internal::parse_key_records(std::string_view text, const LineFormat& format,
                                         Diagnostics& diagnostics) {
  RawKeyframes raw;
  if (!check_encoding(text, diagnostics)) return raw;
  // One key a line at most: a million-key file grows its vector once, not twenty times.
  raw.keys.reserve(static_cast<std::size_t>(std::count(text.begin(), text.end(), '\n')) + 1);
  for_each_line(text, [&](std::string_view line, std::uint32_t line_number) {
    raw.line_count = line_number;
    // Parsed in place, and taken back for a blank, comment or bad line: no copy. The
    // fields past the format's stay 0.
    RawKey& key = raw.keys.emplace_back();
    key.line = line_number;
    if (!parse_record(line, line_number, format, key.value.data(), key.column.data(),
                      diagnostics)) {
      raw.keys.pop_back();
    }
    if (diagnostics.error_count() >= kMaxErrors) {
      diagnostics.error({line_number, 1}, "too many errors; stopping here");
      return false;
    }
    return true;
  });
  return raw;
}

RawKeyframes parse_keyframes(std::string_view text, Diagnostics& diagnostics) {
  static const internal::LineFormat kFormat{kFieldCount, kKeyFieldNames,
                                            "t, x, y, z, xa, ya, za, theta", "a keyframe"};
  return internal::parse_key_records(text, kFormat, diagnostics);
}

}  // namespace keyframe
