// golden_compare EXPECTED_DIR ACTUAL_DIR TOLERANCE
//
// Compares two directories of scene files (the frames and the trail include): the same file names, and in each pair of
// files the same text, except that numbers may differ by up to TOLERANCE (absolute).
// Prints the first difference of each file as FILE:LINE: ... and exits 1 if any.
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include "checker.hpp"

namespace fs = std::filesystem;

namespace {

struct Token {
  bool is_number;
  std::string text;
  double value;
  int line;
};

bool starts_number(const std::string& s, std::size_t i) {
  const char c = s[i];
  if (c >= '0' && c <= '9') return true;
  return (c == '-' || c == '.') && i + 1 < s.size() &&
         ((s[i + 1] >= '0' && s[i + 1] <= '9') || s[i + 1] == '.');
}

std::vector<Token> tokenize(const std::string& s) {
  std::vector<Token> tokens;
  int line = 1;
  std::size_t i = 0;
  while (i < s.size()) {
    // A number starts a token only where an identifier does not continue (KF_Frame2).
    const bool in_word =
        i > 0 && (std::isalnum(static_cast<unsigned char>(s[i - 1])) || s[i - 1] == '_');
    if (!in_word && starts_number(s, i)) {
      char* end = nullptr;
      const double v = std::strtod(s.c_str() + i, &end);
      const std::size_t n = static_cast<std::size_t>(end - (s.c_str() + i));
      if (n > 0) {
        tokens.push_back({true, s.substr(i, n), v, line});
        i += n;
        continue;
      }
    }
    if (s[i] == '\n') ++line;
    if (tokens.empty() || tokens.back().is_number) tokens.push_back({false, "", 0, line});
    tokens.back().text += s[i];
    ++i;
  }
  return tokens;
}

std::string read(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

std::set<std::string> scene_files(const fs::path& dir) {
  std::set<std::string> names;
  for (const auto& entry : fs::directory_iterator(dir)) {
    // The frames, and the trail include (--trail) that keyframe writes beside them; the
    // copies of the template and of `pov` includes are the inputs, not outputs.
    const std::string name = entry.path().filename().string();
    const std::string trail = "trail.inc";
    if (entry.path().extension() == ".pov" ||
        (name.size() >= trail.size() &&
         name.compare(name.size() - trail.size(), trail.size(), trail) == 0))
      names.insert(name);
  }
  return names;
}

}  // namespace

int main(int argc, char** argv) {
  const keyframe::test::Checker checker{"golden_compare", "EXPECTED_DIR ACTUAL_DIR TOLERANCE"};
  checker.expect_arguments(argc, {3});
  const fs::path expected_dir = argv[1], actual_dir = argv[2];
  const double tolerance = checker.number(argv[3], "TOLERANCE");
  const auto expected = scene_files(expected_dir), actual = scene_files(actual_dir);
  int failures = 0;
  for (const auto& name : expected) {
    if (!actual.count(name)) {
      std::cout << name << ": missing from the output\n";
      ++failures;
    }
  }
  for (const auto& name : actual) {
    if (!expected.count(name)) {
      std::cout << name << ": not in the golden files\n";
      ++failures;
    }
  }
  double worst = 0;
  for (const auto& name : expected) {
    if (!actual.count(name)) continue;
    const auto a = tokenize(read(expected_dir / name)), b = tokenize(read(actual_dir / name));
    bool same = a.size() == b.size();
    std::size_t i = 0;
    for (; same && i < a.size(); ++i) {
      if (a[i].is_number != b[i].is_number)
        same = false;
      else if (!a[i].is_number)
        same = a[i].text == b[i].text;
      else {
        const double d = std::fabs(a[i].value - b[i].value);
        worst = std::fmax(worst, d);
        same = d <= tolerance;
      }
    }
    if (!same) {
      const std::size_t at = i > 0 ? i - 1 : 0;
      const int line = at < a.size() ? a[at].line : 0;
      std::cout << (expected_dir / name).string() << ":" << line << ": golden '"
                << (at < a.size() ? a[at].text : "<end>") << "', output '"
                << (at < b.size() ? b[at].text : "<end>") << "'\n";
      ++failures;
    }
  }
  std::cout << expected.size() << " golden files, " << failures
            << " differ (largest number difference " << worst << ", tolerance " << tolerance
            << ")\n";
  return failures == 0 ? 0 : 1;
}
