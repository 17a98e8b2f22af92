// The template's scenery block (scenery.hpp).
#include "keyframe/input/scenery.hpp"

#include <algorithm>
#include <cstddef>
#include <stdexcept>
#include <string>
#include <vector>

#include "default_template.hpp"
#include "line_parser.hpp"

namespace keyframe {

namespace {

constexpr std::string_view kBegin = "// keyframe-scenery: begin";
constexpr std::string_view kEnd = "// keyframe-scenery: end";
constexpr std::string_view kForm =
    "'#declare KF_Name = number;' or '#declare KF_Name = <x, y, z>;'";

// Every name the viewer draws with, and where it goes; exactly one member is set.
struct Name {
  const char* name;
  Vec3 Scenery::*vector;
  double Scenery::*number;
};

constexpr Name kNames[] = {
    {"KF_Ground_Light", &Scenery::ground_light, nullptr},
    {"KF_Ground_Dark", &Scenery::ground_dark, nullptr},
    {"KF_Ground_Diffuse", nullptr, &Scenery::ground_diffuse},
    {"KF_Ground_Ambient", nullptr, &Scenery::ground_ambient},
    {"KF_Ground_Below_Path", nullptr, &Scenery::ground_below_path},
    {"KF_Ground_Below_Camera", nullptr, &Scenery::ground_below_camera},
    {"KF_Square_Steps", nullptr, &Scenery::square_steps},
    {"KF_Square_Growth", nullptr, &Scenery::square_growth},
    {"KF_Square_Distance", nullptr, &Scenery::square_distance},
    {"KF_Square_Reach", nullptr, &Scenery::square_reach},
    {"KF_Square_Blend", nullptr, &Scenery::square_blend},
    {"KF_Sky_Horizon", &Scenery::sky_horizon, nullptr},
    {"KF_Sky_Band", &Scenery::sky_band, nullptr},
    {"KF_Sky_Band_At", nullptr, &Scenery::sky_band_at},
    {"KF_Sky_Zenith", &Scenery::sky_zenith, nullptr},
    {"KF_Fog_Colour", &Scenery::fog_colour, nullptr},
    {"KF_Fog_Distance", nullptr, &Scenery::fog_distance},
    {"KF_Sun_Direction", &Scenery::sun_direction, nullptr},
    {"KF_Sun_Colour", &Scenery::sun_colour, nullptr},
    {"KF_Sun_Brightness", nullptr, &Scenery::sun_brightness},
    {"KF_Fill_Direction", &Scenery::fill_direction, nullptr},
    {"KF_Fill_Colour", &Scenery::fill_colour, nullptr},
    {"KF_Trail_Travelled_Colour", &Scenery::trail_travelled_colour, nullptr},
    {"KF_Trail_Ahead_Colour", &Scenery::trail_ahead_colour, nullptr},
    {"KF_Trail_Key_Colour", &Scenery::trail_key_colour, nullptr},
};

bool is_blank(char c) { return c == ' ' || c == '\t' || c == '\v' || c == '\f'; }
bool is_name_char(char c) {
  return (c >= 'A' && c <= 'Z') || (c >= 'a' && c <= 'z') || (c >= '0' && c <= '9') || c == '_';
}

// One line of the block, read left to right; every error names the column it found.
class LineReader {
 public:
  LineReader(std::string_view line, std::uint32_t number, Diagnostics& diagnostics)
      : line_(line), number_(number), diagnostics_(diagnostics) {}

  void skip_blanks() {
    while (at_ < line_.size() && is_blank(line_[at_])) ++at_;
  }
  bool at_end() const { return at_ == line_.size(); }
  std::size_t column() const { return at_ + 1; }
  bool starts_with(std::string_view text) const { return line_.substr(at_, text.size()) == text; }
  bool take(std::string_view text) {
    if (!starts_with(text)) return false;
    at_ += text.size();
    return true;
  }
  // `what` was expected here: an error naming the word found instead, and false.
  bool expected(const std::string& what) {
    std::size_t end = at_;
    while (end < line_.size() && !is_blank(line_[end])) ++end;
    const std::string found =
        at_end() ? "the end of the line" : quote_token(std::string(line_.substr(at_, end - at_)));
    return error("expected " + what + " in the scenery block, found " + found);
  }
  bool error(const std::string& message, std::size_t column = 0) {
    diagnostics_.error({number_, static_cast<std::uint32_t>(column ? column : at_ + 1)}, message);
    return false;
  }
  std::string_view name() {
    const std::size_t start = at_;
    while (at_ < line_.size() && is_name_char(line_[at_])) ++at_;
    return line_.substr(start, at_ - start);
  }
  bool number(double& value) {
    skip_blanks();
    const std::size_t start = at_;
    while (at_ < line_.size() && !is_blank(line_[at_]) && line_[at_] != ',' && line_[at_] != '>' &&
           line_[at_] != ';') {
      ++at_;
    }
    const std::string_view token = line_.substr(start, at_ - start);
    if (token.empty()) return expected("a number");
    switch (internal::parse_number(token, value)) {
      case internal::NumberStatus::ok:
        return true;
      case internal::NumberStatus::not_a_number:
        return error(
            "expected a number in the scenery block, found " + quote_token(std::string(token)),
            start + 1);
      case internal::NumberStatus::not_finite:
        return error(quote_token(std::string(token)) + " is not a finite number", start + 1);
      case internal::NumberStatus::out_of_range:
        break;
    }
    return error(quote_token(std::string(token)) + " is out of range", start + 1);
  }

 private:
  std::string_view line_;
  std::size_t at_ = 0;
  std::uint32_t number_;
  Diagnostics& diagnostics_;
};

struct Declared {
  std::string name;
  std::uint32_t line = 0;
  std::uint32_t column = 0;  // of the value
  bool is_vector = false;
  Vec3 value;
};

// `#declare KF_Name = number;` or `... = <x, y, z>;`, then a comment or nothing.
bool read_declaration(LineReader& reader, Declared& out) {
  if (!reader.take("#declare")) return reader.expected(std::string(kForm));
  const std::size_t before_name = reader.column();
  reader.skip_blanks();
  if (reader.column() == before_name) return reader.expected("a space after '#declare'");
  if (!reader.starts_with("KF_")) return reader.expected("a name starting 'KF_'");
  out.name = std::string(reader.name());
  reader.skip_blanks();
  if (!reader.take("=")) return reader.expected("'='");
  reader.skip_blanks();
  out.column = static_cast<std::uint32_t>(reader.column());
  out.is_vector = reader.take("<");
  if (out.is_vector) {
    double* const parts[] = {&out.value.x, &out.value.y, &out.value.z};
    for (int i = 0; i < 3; ++i) {
      if (!reader.number(*parts[i])) return false;
      reader.skip_blanks();
      const char* after = i < 2 ? "," : ">";
      if (!reader.take(after)) return reader.expected(std::string("'") + after + "'");
    }
  } else {
    if (!reader.number(out.value.x)) return false;
    out.value.y = out.value.z = out.value.x;
  }
  reader.skip_blanks();
  if (!reader.take(";")) return reader.expected("';'");
  reader.skip_blanks();
  if (!reader.at_end() && !reader.take("//")) return reader.expected("the end of the line");
  return true;
}

// A declaration of a name the viewer draws with, into `scenery`; false after an error.
bool assign(const Declared& declared, Scenery& scenery, Diagnostics& diagnostics) {
  for (const Name& name : kNames) {
    if (declared.name != name.name) continue;
    if (name.vector) {
      scenery.*name.vector = declared.value;
    } else if (declared.is_vector) {
      diagnostics.error({declared.line, declared.column},
                        declared.name + " is a number, not a vector <x, y, z>");
      return false;
    } else {
      scenery.*name.number = declared.value.x;
    }
  }
  return true;
}

std::string_view trimmed(std::string_view line) {
  while (!line.empty() && is_blank(line.front())) line.remove_prefix(1);
  while (!line.empty() && (is_blank(line.back()) || line.back() == '\r')) line.remove_suffix(1);
  return line;
}

// Where the block begins and ends (0 for neither), after reporting a second begin, an
// end before a begin or a begin without an end.
struct Bounds {
  std::uint32_t begin = 0, end = 0;
};
bool find_block(std::string_view text, Bounds& bounds, Diagnostics& diagnostics) {
  bool ok = true;
  internal::for_each_line(text, [&](std::string_view line, std::uint32_t number) {
    const std::string_view content = trimmed(line);
    if (content != kBegin && content != kEnd) return true;
    const SourcePosition where{number, static_cast<std::uint32_t>(line.find('/') + 1)};
    if (content == kBegin && bounds.begin) {
      diagnostics.error(where,
                        "a second scenery block: keyframe reads one (the first begins on "
                        "line " +
                            std::to_string(bounds.begin) + ")");
      ok = false;
    } else if (content == kBegin) {
      bounds.begin = number;
    } else if (!bounds.begin || bounds.end) {
      diagnostics.error(
          where, "the end of a scenery block that has no '" + std::string(kBegin) + "' before it");
      ok = false;
    } else {
      bounds.end = number;
    }
    return ok;
  });
  if (ok && bounds.begin && !bounds.end) {
    diagnostics.error({bounds.begin, 1},
                      "the scenery block has no end line '" + std::string(kEnd) + "'");
    ok = false;
  }
  return ok;
}

// The block's declarations over `scenery`, each name in `declared`; false after
// reporting errors.
bool read_block(std::string_view text, Scenery& scenery, Diagnostics& diagnostics,
                std::vector<Declared>& declared) {
  Bounds bounds;
  if (!find_block(text, bounds, diagnostics)) return false;
  const std::size_t errors_before = diagnostics.error_count();
  internal::for_each_line(text, [&](std::string_view line, std::uint32_t number) {
    if (number >= bounds.end) return false;
    const std::string_view content = trimmed(line);
    if (number <= bounds.begin || content.empty() || content.substr(0, 2) == "//") return true;
    LineReader reader(line, number, diagnostics);
    reader.skip_blanks();
    Declared d;
    d.line = number;
    if (read_declaration(reader, d)) {
      const auto earlier = std::find_if(declared.begin(), declared.end(),
                                        [&](const Declared& e) { return e.name == d.name; });
      if (earlier != declared.end()) {
        diagnostics.error({number, d.column}, d.name +
                                                  " is declared twice in the scenery block "
                                                  "(first on line " +
                                                  std::to_string(earlier->line) + ")");
      } else if (assign(d, scenery, diagnostics)) {
        declared.push_back(d);
      }
    }
    return diagnostics.error_count() - errors_before < internal::kMaxErrors;
  });
  return diagnostics.error_count() == errors_before;
}

}  // namespace

const Scenery& default_scenery() {
  static const Scenery scenery = [] {
    Scenery s;
    Diagnostics diagnostics("templates/default.inc");
    std::vector<Declared> declared;
    if (!read_block(kDefaultTemplate, s, diagnostics, declared)) {
      throw std::logic_error(diagnostics.format(diagnostics.items().front()));
    }
    // Every value is the template's: none is written a second time here.
    for (const Name& name : kNames) {
      bool found = false;
      for (const Declared& d : declared) found = found || d.name == name.name;
      if (!found) {
        throw std::logic_error(std::string("templates/default.inc's scenery block declares no ") +
                               name.name);
      }
    }
    return s;
  }();
  return scenery;
}

std::optional<Scenery> read_scenery(std::string_view template_text, Diagnostics& diagnostics) {
  Scenery scenery = default_scenery();
  std::vector<Declared> declared;
  if (!read_block(template_text, scenery, diagnostics, declared)) return std::nullopt;
  return scenery;
}

}  // namespace keyframe
