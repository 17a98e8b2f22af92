// Errors and warnings about an input, each tied to a place in it.
//
// Every message is printed as `FILE:LINE:COL: error: MESSAGE` (or `warning:`), the
// form compilers use, so that editors can jump to it. LINE and COL count from 1;
// COL counts bytes from the start of the line (after a UTF-8 byte-order mark on
// line 1).
#pragma once

#include <cstdint>
#include <string>
#include <vector>

namespace keyframe {

enum class Severity { warning, error };

struct SourcePosition {
  std::uint32_t line = 0;
  std::uint32_t column = 0;
};

struct Diagnostic {
  Severity severity = Severity::error;
  SourcePosition where;
  std::string message;
};

class Diagnostics {
 public:
  explicit Diagnostics(std::string source_name) : source_name_(std::move(source_name)) {}

  void error(SourcePosition where, std::string message);
  void warning(SourcePosition where, std::string message);

  const std::string& source_name() const { return source_name_; }
  const std::vector<Diagnostic>& items() const { return items_; }
  std::size_t error_count() const { return error_count_; }
  bool has_errors() const { return error_count_ > 0; }

  // "FILE:LINE:COL: error: MESSAGE"
  std::string format(const Diagnostic& d) const;

 private:
  std::string source_name_;
  std::vector<Diagnostic> items_;
  std::size_t error_count_ = 0;
};

// A number of any size as it may be shown in a message: 10 significant digits, so
// 1e308 is "1e+308" rather than 309 digits ("25000000000", "0.1", "-1.5e-07").
std::string message_number(double value);

// A token as it may be quoted in a message: printable ASCII as is, other bytes as
// \xNN, and long tokens cut short, so that a message is always one readable line.
std::string quote_token(const std::string& token);

}  // namespace keyframe
