// Keyframes as parsed: the numbers exactly as written, with where each was written.
// Nothing here is checked beyond "eight finite numbers a line"; the rules a usable
// track obeys are checked by build_track() (track.hpp).
#pragma once

#include <array>
#include <cstdint>
#include <string_view>
#include <vector>

#include "keyframe/base/diagnostics.hpp"

namespace keyframe {

// The eight fields of a keyframe line, in file order.
enum Field : int { kTime, kX, kY, kZ, kAxisX, kAxisY, kAxisZ, kAngle, kFieldCount };

// Names used in messages: "t", "x", ..., "theta".
const char* field_name(int field);

struct RawKey {
  std::array<double, kFieldCount> value{};
  std::uint32_t line = 0;
  std::array<std::uint32_t, kFieldCount> column{};

  SourcePosition position_of(int field) const { return {line, column[field]}; }
};

struct RawKeyframes {
  std::vector<RawKey> keys;
  std::uint32_t line_count = 0;  // lines read, blank and comment lines included
};

// Parses keyframe text (see docs/file-format.md). Every problem found is reported to
// `diagnostics` with its line and column; lines with errors are left out of the result.
// The text may start with a UTF-8 byte-order mark; lines end in LF, CRLF or CR.
RawKeyframes parse_keyframes(std::string_view text, Diagnostics& diagnostics);

}  // namespace keyframe
