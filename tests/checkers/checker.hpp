// What every checker does with its command line, its images and its tables, in one
// place, so that each refuses the same mistakes the same way: a test that passes a
// typo ("0.4x", "1e-9,") must stop with the usage status, not check against 0.
//
// Exit statuses, as the tests expect them: 2 for a bad command line, 1 for a file
// that cannot be read (the run under test wrote nothing usable) or a failed check.
#pragma once

#include <cctype>
#include <cerrno>
#include <climits>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <initializer_list>
#include <iostream>
#include <sstream>
#include <string>
#include <type_traits>
#include <vector>

#include "ppm.hpp"

namespace keyframe::test {

// A checker's name and the arguments of its usage line ("IMAGE.ppm MIN_SHARE").
struct Checker {
  const char* name;
  const char* synopsis;

  // "NAME: WHY" first when there is a why, then "usage: NAME SYNOPSIS"; exit 2.
  [[noreturn]] void usage(const std::string& why = "") const {
    if (!why.empty()) std::cerr << name << ": " << why << "\n";
    std::cerr << "usage: " << name << " " << synopsis << "\n";
    std::exit(2);
  }

  // The usage unless argc - 1, the arguments after the program's name, is one of `counts`.
  void expect_arguments(int argc, std::initializer_list<int> counts) const {
    for (const int count : counts) {
      if (argc - 1 == count) return;
    }
    usage();
  }
  void expect_at_least(int argc, int count) const {
    if (argc - 1 < count) usage();
  }

  // WHAT names the argument as the usage line does (FRAMING, "turn's DEGREES").
  [[noreturn]] void refuse(const std::string& what, const char* text, const char* why) const {
    std::cerr << name << ": " << what << " is '" << text << "', " << why << "\n";
    std::exit(2);
  }

  double number(const char* text, const std::string& what) const {
    return real<double>(text, what);
  }
  // For the checks that compute in long double: strtold reads the text itself, where
  // a double read first would already have rounded it.
  long double long_number(const char* text, const std::string& what) const {
    return real<long double>(text, what);
  }

  int whole(const char* text, const std::string& what) const {
    if (!starts_number(text)) refuse(what, text, "not a whole number");
    char* end = nullptr;
    errno = 0;
    const long value = std::strtol(text, &end, 10);
    if (*end != '\0') refuse(what, text, "not a whole number");
    if (errno == ERANGE || value < INT_MIN || value > INT_MAX) refuse(what, text, "out of range");
    return static_cast<int>(value);
  }

  // A binary PPM, or exit 1 naming the file.
  Image image(const char* path) const {
    if (!std::ifstream(path, std::ios::binary)) {
      std::cerr << name << ": cannot read " << path << "\n";
      std::exit(1);
    }
    Image image;
    if (!read_ppm(path, image)) std::exit(1);  // read_ppm has said why, naming the file
    return image;
  }

 private:
  // strtod and strtol skip leading white space: an argument that starts with it was
  // quoted wrong, and is refused like any other stray character.
  static bool starts_number(const char* text) {
    return *text != '\0' && !std::isspace(static_cast<unsigned char>(*text));
  }

  template <typename T>
  T real(const char* text, const std::string& what) const {
    if (!starts_number(text)) refuse(what, text, "not a number");
    char* end = nullptr;
    T value;
    if constexpr (std::is_same_v<T, long double>) {
      value = std::strtold(text, &end);
    } else {
      value = std::strtod(text, &end);
    }
    if (*end != '\0') refuse(what, text, "not a number");
    // A limit of inf or nan would make its check pass, or fail, whatever was measured.
    if (!std::isfinite(value)) refuse(what, text, "not a finite number");
    return value;
  }
};

// A CSV table of numbers under a header of names, as keyframe's --poses and --keys
// write them.
struct CsvTable {
  std::vector<std::string> header;
  std::vector<std::vector<double>> rows;
};

inline std::vector<std::string> split_csv(const std::string& line) {
  std::vector<std::string> fields;
  std::stringstream in(line);
  std::string field;
  while (std::getline(in, field, ',')) fields.push_back(field);
  return fields;
}

// False with `error` set ("PATH: 'x' is not a number") when the file cannot be read,
// has no header, or has a row that is not as many numbers as the header has names.
inline bool read_csv_table(const std::string& path, CsvTable& table, std::string& error) {
  std::ifstream in(path);
  if (!in) {
    error = "cannot read " + path;
    return false;
  }
  std::string line;
  if (!std::getline(in, line)) {
    error = path + " is empty";
    return false;
  }
  table.header = split_csv(line);
  while (std::getline(in, line)) {
    std::vector<double> row;
    for (const std::string& field : split_csv(line)) {
      char* end = nullptr;
      row.push_back(std::strtod(field.c_str(), &end));
      if (field.empty() || *end != '\0') {
        error = path + ": '" + field + "' is not a number";
        return false;
      }
    }
    if (row.size() != table.header.size()) {
      error = path + ": a row of " + std::to_string(row.size()) + " fields under a header of " +
              std::to_string(table.header.size());
      return false;
    }
    table.rows.push_back(row);
  }
  return true;
}

}  // namespace keyframe::test
