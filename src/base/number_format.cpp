// Number formatting: below every stage that writes or quotes scene numbers.
#include "keyframe/base/number_format.hpp"

#include <charconv>
#include <cmath>
#include <initializer_list>
#include <stdexcept>

namespace keyframe {

void append_number(std::string& out, double value) {
  if (!std::isfinite(value)) {
    throw std::logic_error("internal error: a non-finite number reached the scene writer");
  }
  // Fixed notation never needs more than 309 digits before the point plus the decimals.
  char buffer[400];
  const auto result = std::to_chars(buffer, buffer + sizeof buffer, value, std::chars_format::fixed,
                                    kSceneDecimals);
  const char* begin = buffer;
  const char* end = result.ptr;
  // Drop trailing zeros, and the point if nothing follows it: "2.5000000000" -> "2.5".
  while (end[-1] == '0') --end;
  if (end[-1] == '.') --end;
  // Whatever rounded to zero is written "0", never "-0".
  if (end - begin == 2 && begin[0] == '-' && begin[1] == '0') ++begin;
  out.append(begin, end);
}

std::string format_number(double value) {
  std::string out;
  append_number(out, value);
  return out;
}

namespace {

void append_components(std::string& out, std::initializer_list<double> components) {
  out += '<';
  const char* separator = "";
  for (const double c : components) {
    out += separator;
    append_number(out, c);
    separator = ", ";
  }
  out += '>';
}

}  // namespace

void append_vector(std::string& out, Vec3 v) { append_components(out, {v.x, v.y, v.z}); }

void append_vector2(std::string& out, double x, double y) { append_components(out, {x, y}); }

}  // namespace keyframe
