// The scene file's parser (scene_file.hpp): text -> SceneFile. What the named files
// hold is the load stage's business.
#include "keyframe/input/scene_file.hpp"

#include <algorithm>
#include <array>
#include <cctype>
#include <cstdint>
#include <string>

#include "line_parser.hpp"

namespace keyframe {

namespace {

constexpr std::string_view kObject = "object";
constexpr const char* kForm =
    "object NAME KEYFILE [radius R] [pov FILE] [mesh FILE] [weight W] [translation MODE] "
    "[rotation MODE]";

// The words that may follow KEYFILE, each with its value.
enum class Word { radius, pov, mesh, weight, translation, rotation };
constexpr std::array<std::string_view, 6> kWords = {"radius", "pov",         "mesh",
                                                    "weight", "translation", "rotation"};

bool is_blank(char c) { return c == ' ' || c == '\t'; }
bool is_name_char(char c) {
  return (c >= 'A' && c <= 'Z') || (c >= 'a' && c <= 'z') || (c >= '0' && c <= '9') || c == '_';
}

// A word of a line: its text as written (quotes and all, for messages), its value (a
// quoted path without its quotes) and its column.
struct Token {
  std::string_view text;
  std::string_view value;
  std::uint32_t column = 0;
  bool quoted = false;
};

std::optional<Word> known_word(const Token& token) {
  if (token.quoted) return std::nullopt;
  for (std::size_t i = 0; i < kWords.size(); ++i) {
    if (token.text == kWords[i]) return static_cast<Word>(i);
  }
  return std::nullopt;
}

std::string quoted(std::string_view text) { return quote_token(std::string(text)); }

// "'radius', 'pov', ... or 'rotation'"
std::string word_list() {
  std::string list;
  for (std::size_t i = 0; i < kWords.size(); ++i) {
    list += (i == 0 ? "" : i + 1 == kWords.size() ? " or " : ", ");
    list += "'" + std::string(kWords[i]) + "'";
  }
  return list;
}

// One insertion, deletion, substitution or swap of two neighbours apart (Damerau):
// "raduis" is one slip of the fingers from "radius", though two edits by Levenshtein's
// count.
bool one_slip_apart(std::string_view a, std::string_view b) {
  if (a.size() < b.size()) std::swap(a, b);
  if (a.size() - b.size() > 1) return false;
  std::size_t i = 0;
  while (i < b.size() && a[i] == b[i]) ++i;
  if (i == b.size()) return a.size() != b.size();  // equal, or one byte added at the end
  if (a.size() != b.size()) return a.substr(i + 1) == b.substr(i);
  if (a.substr(i + 1) == b.substr(i + 1)) return true;
  return i + 1 < a.size() && a[i] == b[i + 1] && a[i + 1] == b[i] &&
         a.substr(i + 2) == b.substr(i + 2);
}

// The words of one line, up to a comment; false after reporting a quote out of place.
class LineSplitter {
 public:
  LineSplitter(std::string_view line, std::uint32_t number, Diagnostics& diagnostics)
      : line_(line), number_(number), diagnostics_(diagnostics) {}

  bool split(std::vector<Token>& tokens) {
    std::size_t i = 0;
    while (true) {
      while (i < line_.size() && is_blank(line_[i])) ++i;
      if (i == line_.size() || line_[i] == '#') return true;
      Token token;
      token.column = column(i);
      const std::size_t end = line_[i] == '"' ? quoted_end(i, token) : bare_end(i);
      if (end == std::string_view::npos) return false;
      token.text = line_.substr(i, end - i);
      if (!token.quoted) token.value = token.text;
      tokens.push_back(token);
      i = end;
      end_column_ = column(i);
    }
  }
  // Just past the line's last word: where a missing word is reported.
  std::uint32_t end_column() const { return end_column_; }

 private:
  std::uint32_t column(std::size_t offset) const { return 1 + static_cast<std::uint32_t>(offset); }
  bool ends_word(std::size_t at) const {
    return at == line_.size() || is_blank(line_[at]) || line_[at] == '#';
  }
  std::size_t quote_inside(std::size_t at) {
    diagnostics_.error({number_, column(at)},
                       "a '\"' inside a path: a path in quotes runs from one '\"' to the next "
                       "and cannot hold one");
    return std::string_view::npos;
  }
  std::size_t bare_end(std::size_t start) {
    std::size_t end = start;
    while (!ends_word(end)) {
      if (line_[end] == '"') return quote_inside(end);
      ++end;
    }
    return end;
  }
  // A path in quotes may hold blanks and '#'.
  std::size_t quoted_end(std::size_t start, Token& token) {
    const std::size_t close = line_.find('"', start + 1);
    if (close == std::string_view::npos) {
      diagnostics_.error({number_, column(start)},
                         "the path " + quoted(line_.substr(start)) + " has no closing '\"'");
      return close;
    }
    if (close == start + 1) {
      diagnostics_.error({number_, column(start)},
                         "expected a path between the quotes, found \"\"");
      return std::string_view::npos;
    }
    if (!ends_word(close + 1)) return quote_inside(close);
    token.quoted = true;
    token.value = line_.substr(start + 1, close - start - 1);
    return close + 1;
  }

  std::string_view line_;
  std::uint32_t number_;
  Diagnostics& diagnostics_;
  std::uint32_t end_column_ = 1;
};

// The names taken so far: a second use is an error naming the first's line. Names
// that differ only in case are one name, so that files named after objects do not
// overwrite each other on a file system that ignores case.
struct TakenName {
  std::string folded;
  std::string name;
  std::uint32_t line = 0;
};

std::string folded(std::string_view name) {
  std::string out(name);
  for (char& c : out) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return out;
}

// One `object` line, read word by word into `object`; false once it had an error.
class ObjectLine {
 public:
  ObjectLine(const std::vector<Token>& tokens, std::uint32_t number, std::uint32_t end_column,
             Diagnostics& diagnostics)
      : tokens_(tokens), number_(number), end_column_(end_column), diagnostics_(diagnostics) {}

  // Where `weight` gave its value, if it did.
  const std::optional<SourcePosition>& weight_at() const { return weight_at_; }

  bool read(SceneObject& object, std::vector<TakenName>& taken) {
    object.where = at(tokens_[0]);
    if (!read_name(object.name, taken)) return false;
    if (!read_keys(object.keys)) return false;
    std::array<std::uint32_t, kWords.size()> given_at{};  // the column of each word given
    for (std::size_t i = 3; i < tokens_.size(); ++i) {
      const std::optional<Word> word = known_word(tokens_[i]);
      if (!word) return unknown_word(tokens_[i]);
      const std::size_t index = static_cast<std::size_t>(*word);
      if (given_at[index]) {
        error(tokens_[i], quoted(tokens_[i].text) +
                              " is given twice on this line (first at column " +
                              std::to_string(given_at[index]) + ")");
      }
      given_at[index] = tokens_[i].column;
      if (i + 1 == tokens_.size() || known_word(tokens_[i + 1])) {
        missing_value(*word, i + 1);
        continue;
      }
      read_value(*word, tokens_[++i], object);
    }
    return ok_;
  }

 private:
  SourcePosition at(const Token& token) const { return {number_, token.column}; }
  void error(const Token& token, std::string message) {
    diagnostics_.error(at(token), std::move(message));
    ok_ = false;
  }
  // What stands at `index`, for a message: a word, or the end of the line.
  std::string found(std::size_t index) const {
    if (index >= tokens_.size()) return "the end of the line";
    return (known_word(tokens_[index]) ? "the word " : "") + quoted(tokens_[index].text);
  }
  bool expected(std::size_t index, const std::string& what) {
    const SourcePosition where =
        index < tokens_.size() ? at(tokens_[index]) : SourcePosition{number_, end_column_};
    diagnostics_.error(where, "expected " + what + ", found " + found(index));
    return ok_ = false;
  }

  bool read_name(std::string& name, std::vector<TakenName>& taken) {
    if (tokens_.size() < 2) {
      return expected(1, std::string("a NAME after 'object' (") + kForm + ")");
    }
    const Token& token = tokens_[1];
    const bool valid =
        !token.quoted && std::all_of(token.text.begin(), token.text.end(), is_name_char);
    if (!valid) return expected(1, "a NAME of letters, digits and '_' after 'object'");
    if (token.text.size() > kMaxObjectNameLength) {
      error(token, "the name " + quoted(token.text) + " is " + std::to_string(token.text.size()) +
                       " characters long, more than " + std::to_string(kMaxObjectNameLength) +
                       ": it becomes part of POV-Ray names such as KF_" + std::string(token.text) +
                       "_Orientation");
      return false;
    }
    name = std::string(token.text);
    const std::string key = folded(name);
    // The frame declares KF_<NAME>_Radius and the like beside the names every frame has:
    // these NAMEs would redeclare one of those (KF_Object_Radius, KF_Path_Radius) or
    // read as one of their families (KF_Camera_*, KF_Trail_*, ...).
    static const char* const kReserved[] = {"object", "path",     "camera",  "trail",
                                            "frame",  "subframe", "template"};
    for (const char* reserved : kReserved) {
      if (key != reserved) continue;
      error(token, "the name " + quoted(token.text) +
                       " is reserved: the frames already declare KF_" + std::string(token.text) +
                       "_... names of their own (reserved: Object, Path, Camera, Trail, Frame, "
                       "Subframe, Template, in any case)");
      return false;
    }
    const auto first = std::find_if(taken.begin(), taken.end(),
                                    [&](const TakenName& t) { return t.folded == key; });
    if (first == taken.end()) {
      taken.push_back({key, name, number_});
      return true;
    }
    const std::string also = first->name == name ? ""
                                                 : " as " + quoted(first->name) +
                                                       ": names must differ in more than case";
    error(token, "the name " + quoted(name) + " is taken already, on line " +
                     std::to_string(first->line) + also);
    return false;
  }

  bool read_keys(ScenePath& keys) {
    if (tokens_.size() < 3 || known_word(tokens_[2])) {
      return expected(2, "a KEYFILE after the name " + quoted(tokens_[1].text));
    }
    keys = {std::string(tokens_[2].value), at(tokens_[2])};
    return true;
  }

  bool unknown_word(const Token& token) {
    std::string message =
        "expected one of " + word_list() + " after KEYFILE, found " + quoted(token.text);
    for (const std::string_view word : kWords) {
      if (!token.quoted && one_slip_apart(token.text, word)) {
        message += "; did you mean '" + std::string(word) + "'?";
        break;
      }
    }
    if (token.text == kObject) message += " (one object a line)";
    error(token, std::move(message));
    return false;  // what follows cannot be told apart from its value: the line ends here
  }

  void missing_value(Word word, std::size_t index) {
    const bool number = word == Word::radius || word == Word::weight;
    expected(index, std::string(number ? "a number" : "a FILE") + " after '" +
                        std::string(kWords[static_cast<std::size_t>(word)]) + "'");
  }

  void read_value(Word word, const Token& token, SceneObject& object) {
    switch (word) {
      case Word::radius:
        object.radius = number(token, "radius", "above 0", [](double v) { return v > 0; });
        return;
      case Word::weight:
        weight_at_ = at(token);
        object.weight =
            number(token, "weight", "of 0 or more", [](double v) { return v >= 0; }).value_or(1);
        return;
      case Word::pov:
        object.pov = ScenePath{std::string(token.value), at(token)};
        return;
      case Word::mesh:
        object.mesh = ScenePath{std::string(token.value), at(token)};
        return;
      // A mode's word is checked by load, which knows the modes (motion/).
      case Word::translation:
        object.translation = ScenePath{std::string(token.value), at(token)};
        return;
      case Word::rotation:
        object.rotation = ScenePath{std::string(token.value), at(token)};
        return;
    }
  }

  template <typename Allowed>
  std::optional<double> number(const Token& token, const char* word, const char* range,
                               Allowed allowed) {
    double value = 0;
    if (!token.quoted && internal::parse_number(token.text, value) == internal::NumberStatus::ok &&
        allowed(value)) {
      return value;
    }
    error(token, std::string("expected a finite number ") + range + " for " + word + ", found " +
                     quoted(token.text));
    return std::nullopt;
  }

  const std::vector<Token>& tokens_;
  std::uint32_t number_;
  std::uint32_t end_column_;
  Diagnostics& diagnostics_;
  bool ok_ = true;
  std::optional<SourcePosition> weight_at_;
};

// What the lines read so far hold.
struct Reading {
  SceneFile scene;
  std::vector<TakenName> taken;
  std::vector<SourcePosition> weights_at;  // each object's weight, or its `object` word
  bool saw_object_line = false;
};

void read_line(std::string_view line, std::uint32_t number, Reading& reading,
               Diagnostics& diagnostics) {
  if (!internal::check_line_length(line, number, "a scene file", diagnostics) ||
      !internal::check_text_bytes(line, 0, number, diagnostics)) {
    return;
  }
  std::vector<Token> tokens;
  LineSplitter splitter(line, number, diagnostics);
  if (!splitter.split(tokens) || tokens.empty()) return;
  if (tokens[0].quoted || tokens[0].text != kObject) {
    diagnostics.error({number, tokens[0].column},
                      std::string("expected '") + kForm + "', found " + quoted(tokens[0].text));
    return;
  }
  reading.saw_object_line = true;
  SceneObject object;
  ObjectLine object_line(tokens, number, splitter.end_column(), diagnostics);
  if (!object_line.read(object, reading.taken)) return;
  reading.weights_at.push_back(object_line.weight_at().value_or(object.where));
  reading.scene.objects.push_back(std::move(object));
}

// What the whole file must hold once every line is read.
void check_whole_file(const Reading& reading, std::size_t errors_before, Diagnostics& diagnostics) {
  // A line left out for its errors might have held what is missing.
  if (diagnostics.error_count() > errors_before) return;
  if (!reading.saw_object_line) {
    diagnostics.error(
        {1, 1}, std::string("the scene file holds no object: expected lines '") + kForm + "'");
    return;
  }
  const std::vector<SceneObject>& objects = reading.scene.objects;
  const bool none_framed = std::none_of(objects.begin(), objects.end(),
                                        [](const SceneObject& o) { return o.weight > 0; });
  if (none_framed) {
    diagnostics.error(reading.weights_at.front(),
                      "no object is framed: at least one needs a weight above 0");
  }
}

}  // namespace

bool is_scene_file(std::string_view text) {
  bool scene = false;
  internal::for_each_line(text, [&](std::string_view line, std::uint32_t) {
    std::size_t i = 0;
    while (i < line.size() && is_blank(line[i])) ++i;
    if (i == line.size() || line[i] == '#') return true;  // blank or comment: read on
    const std::size_t end = i + kObject.size();
    scene = line.substr(i, kObject.size()) == kObject &&
            (end == line.size() || is_blank(line[end]) || line[end] == '#');
    return false;
  });
  return scene;
}

SceneFile parse_scene_file(std::string_view text, Diagnostics& diagnostics) {
  Reading reading;
  if (!internal::check_encoding(text, diagnostics)) return reading.scene;
  const std::size_t errors_before = diagnostics.error_count();
  internal::for_each_line(text, [&](std::string_view line, std::uint32_t number) {
    read_line(line, number, reading, diagnostics);
    if (diagnostics.error_count() - errors_before >= internal::kMaxErrors) {
      diagnostics.error({number, 1}, "too many errors; stopping here");
      return false;
    }
    return true;
  });
  check_whole_file(reading, errors_before, diagnostics);
  return std::move(reading.scene);
}

}  // namespace keyframe
