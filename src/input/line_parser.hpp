// What the stages share and nobody outside src/ needs.
#pragma once

#include <cstdint>
#include <cstring>
#include <string_view>

#include "keyframe/base/diagnostics.hpp"
#include "keyframe/input/raw_keyframes.hpp"

namespace keyframe::internal {

// A line of numbers: how many, their names in messages, and the whole form
// ("t, x, y, z, xa, ya, za, theta").
struct LineFormat {
  int field_count;
  const char* const* field_names;
  const char* form;
  const char* record;  // "a keyframe", "a table line"
};

enum class NumberStatus { ok, not_a_number, not_finite, out_of_range };

// A number as the keyframe files write it (a leading '+' allowed), in `value` when the
// status is ok.
NumberStatus parse_number(std::string_view token, double& value);

// Parses one line of `format` (comments, blank lines, comma and/or space separators;
// docs/file-format.md). True when it held a whole record, with `values` and
// `columns` filled; false for a blank or comment line, or after reporting an error.
bool parse_record(std::string_view line, std::uint32_t line_number, const LineFormat& format,
                  double* values, std::uint32_t* columns, Diagnostics& diagnostics);

// Every line of `text` as a key of `format` (its fields first in RawKey's order, the
// rest 0): the keyframes' and the camera keys' parser. Stops after kMaxErrors errors.
RawKeyframes parse_key_records(std::string_view text, const LineFormat& format,
                               Diagnostics& diagnostics);

// No line of a keyframe or table file comes near this; a longer one is a binary or
// generated file gone wrong, and quoting it would flood the terminal.
constexpr std::size_t kMaxLineBytes = 64 * 1024;

// Whole-file checks before any line is read: a file in UTF-16 (which editors on some
// systems save by default) gets one message instead of one per line. False after
// reporting an error.
bool check_encoding(std::string_view text, Diagnostics& diagnostics);

// A line longer than kMaxLineBytes is reported at its start ("this does not look like
// `file_kind`") before anything else: false after reporting it.
bool check_line_length(std::string_view line, std::uint32_t line_number, const char* file_kind,
                       Diagnostics& diagnostics);

// Bytes no text file holds, from `from` to the end of the line (a NUL, bytes that are
// not UTF-8): nothing can be trusted in a line that is not text. False after reporting
// the first.
bool check_text_bytes(std::string_view line, std::size_t from, std::uint32_t line_number,
                      Diagnostics& diagnostics);

// Calls visit(line, line_number) for every line of `text`, after a UTF-8 byte-order
// mark, without its line end (LF, CRLF, or a lone CR as old Mac editors write);
// stops early when visit returns false.
template <typename Visit>
void for_each_line(std::string_view text, Visit visit) {
  constexpr std::string_view kByteOrderMark = "\xEF\xBB\xBF";
  if (text.substr(0, kByteOrderMark.size()) == kByteOrderMark) {
    text.remove_prefix(kByteOrderMark.size());
  }
  std::uint32_t line_number = 0;
  std::size_t start = 0;
  while (start < text.size()) {
    ++line_number;
    // memchr for '\n', then for a '\r' before it: two vectorised scans, where
    // find_first_of("\r\n") tests each byte against each of the two.
    const char* begin = text.data() + start;
    const std::size_t rest = text.size() - start;
    const void* newline = std::memchr(begin, '\n', rest);
    std::size_t length =
        newline ? static_cast<std::size_t>(static_cast<const char*>(newline) - begin) : rest;
    std::size_t next = start + length + 1;
    if (const void* cr = std::memchr(begin, '\r', length)) {
      const std::size_t at = static_cast<std::size_t>(static_cast<const char*>(cr) - begin);
      next = at + 1 == length ? next : start + at + 1;  // CRLF, or a lone CR ends the line
      length = at;
    }
    if (!visit(text.substr(start, length), line_number)) return;
    start = next;
  }
}

// A file that is wrong on every line would otherwise bury the first message.
constexpr std::size_t kMaxErrors = 50;

}  // namespace keyframe::internal
