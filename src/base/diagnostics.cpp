#include "keyframe/base/diagnostics.hpp"

#include <cstdio>

namespace keyframe {

void Diagnostics::error(SourcePosition where, std::string message) {
  items_.push_back({Severity::error, where, std::move(message)});
  ++error_count_;
}

void Diagnostics::warning(SourcePosition where, std::string message) {
  items_.push_back({Severity::warning, where, std::move(message)});
}

std::string Diagnostics::format(const Diagnostic& d) const {
  std::string out = source_name_;
  out += ':' + std::to_string(d.where.line) + ':' + std::to_string(d.where.column) + ": ";
  out += d.severity == Severity::error ? "error: " : "warning: ";
  out += d.message;
  return out;
}

std::string message_number(double value) {
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%.10g", value == 0 ? 0.0 : value);  // no "-0"
  return buffer;
}

std::string quote_token(const std::string& token) {
  // Long enough for any sensible number, short enough for one line of a terminal.
  constexpr std::size_t kMaxShown = 40;
  std::string out = "'";
  for (std::size_t i = 0; i < token.size() && i < kMaxShown; ++i) {
    const unsigned char c = static_cast<unsigned char>(token[i]);
    if (c >= 0x20 && c < 0x7f) {
      out += static_cast<char>(c);
    } else {
      char buffer[5];
      std::snprintf(buffer, sizeof buffer, "\\x%02X", c);
      out += buffer;
    }
  }
  if (token.size() > kMaxShown) out += "...";
  out += "'";
  return out;
}

}  // namespace keyframe
