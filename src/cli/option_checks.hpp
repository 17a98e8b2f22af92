// CLI11 pieces the option table is made of: number checks that refuse NaN, words
// that set an enum, a direction, and the nearest option to a typo.
#pragma once

#include <CLI/CLI.hpp>
#include <algorithm>
#include <cctype>
#include <cstddef>
#include <string>
#include <utility>
#include <vector>

#include "keyframe/base/math.hpp"

namespace keyframe::cli {

// A number option's check: `accepts` decides, `expected` says what it wants. CLI11's
// own number checks let "nan" through (every comparison with NaN is false): each
// `accepts` below is written so that NaN fails.
template <typename Accepts>
CLI::Validator number_in(Accepts accepts, const std::string& expected) {
  return CLI::Validator(
      [accepts, expected](std::string& text) -> std::string {
        double value = 0;
        if (!CLI::detail::lexical_cast(text, value) || !accepts(value)) {
          return "expected " + expected + ", got '" + text + "'";
        }
        return {};
      },
      "");
}

// (0, highest]; the upper bounds keep every product downstream finite: with times and
// coordinates within 1e9 (input/track_builder.cpp), frame counts stay below 2e15 and
// camera distances below 1e19.
CLI::Validator positive_up_to(double highest);
// (0, 1).
CLI::Validator open_unit_interval();
// (0, 1]: --shutter, a share of the frame interval that may be all of it.
CLI::Validator share_up_to_one();
// [0, highest].
CLI::Validator zero_up_to(double highest);

// "X,Y,Z" (spaces allowed): three finite numbers within 1e9, not all zero. False with
// `error` set otherwise.
bool parse_direction(const std::string& text, Vec3& out, std::string& error);

template <typename Whole>
CLI::Validator whole_number(Whole lo, Whole hi) {
  return CLI::Validator(
      [lo, hi](std::string& text) -> std::string {
        Whole value = 0;
        if (!CLI::detail::lexical_cast(text, value) || value < lo || value > hi) {
          return "expected a whole number from " + std::to_string(lo) + " to " +
                 std::to_string(hi) + ", got '" + text + "'";
        }
        return {};
      },
      "");
}

// An option that takes one of a few words (any case) and sets an enum.
template <typename Enum>
CLI::Option* add_choice(CLI::App& app, const std::string& name, Enum& target,
                        const std::vector<std::pair<std::string, Enum>>& choices,
                        const std::string& description) {
  std::vector<std::string> words;
  std::string names, current;
  for (const auto& [word, value] : choices) {
    words.push_back(word);
    names += (names.empty() ? "" : "|") + word;
    if (value == target) current = word;
  }
  return app
      .add_option_function<std::string>(
          name,
          [&target, choices](const std::string& typed) {
            std::string word = typed;
            std::transform(word.begin(), word.end(), word.begin(),
                           [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
            for (const auto& [choice, value] : choices) {
              if (choice == word) target = value;
            }
          },
          description)
      ->type_name(names)
      ->default_str(current)
      ->check(CLI::IsMember(words, CLI::ignore_case).description(""));
}

// Levenshtein distance, for suggestions.
std::size_t edit_distance(const std::string& a, const std::string& b);

// For "unknown option '--fsp'": "; did you mean '--fps'?" when a real option is close,
// else "".
std::string suggestion(const CLI::App& app, const std::string& unknown);

}  // namespace keyframe::cli
