// CLI11 pieces of the option table.
#include "option_checks.hpp"

#include <cmath>

#include "keyframe/base/number_format.hpp"

namespace keyframe::cli {

CLI::Validator positive_up_to(double highest) {
  return number_in([highest](double v) { return v > 0 && v <= highest; },
                   "a number greater than 0 and at most " + format_number(highest));
}

CLI::Validator open_unit_interval() {
  return number_in([](double v) { return v > 0 && v < 1; },
                   "a number greater than 0 and less than 1");
}

CLI::Validator share_up_to_one() {
  return number_in([](double v) { return v > 0 && v <= 1; },
                   "a number greater than 0 and at most 1");
}

CLI::Validator zero_up_to(double highest) {
  return number_in([highest](double v) { return v >= 0 && v <= highest; },
                   "a number from 0 to " + keyframe::format_number(highest));
}

bool parse_direction(const std::string& text, Vec3& out, std::string& error) {
  std::vector<double> values;
  std::size_t start = 0;
  while (start <= text.size()) {
    const std::size_t comma = std::min(text.find(',', start), text.size());
    std::string field = text.substr(start, comma - start);
    field.erase(0, field.find_first_not_of(" \t"));
    field.erase(field.find_last_not_of(" \t") + 1);
    double value = 0;
    if (!CLI::detail::lexical_cast(field, value) || !std::isfinite(value) ||
        std::fabs(value) > 1e9) {
      error = "expected three numbers X,Y,Z, got '" + text + "'";
      return false;
    }
    values.push_back(value);
    start = comma + 1;
  }
  if (values.size() != 3) {
    error = "expected three numbers X,Y,Z, got '" + text + "'";
    return false;
  }
  out = {values[0], values[1], values[2]};
  if (out.x == 0 && out.y == 0 && out.z == 0) {
    error =
        "the direction 0,0,0 points nowhere: give where the camera is seen from the object, "
        "e.g. 0.45,0.3,-1";
    return false;
  }
  return true;
}

std::size_t edit_distance(const std::string& a, const std::string& b) {
  std::vector<std::size_t> row(b.size() + 1);
  for (std::size_t j = 0; j <= b.size(); ++j) row[j] = j;
  for (std::size_t i = 1; i <= a.size(); ++i) {
    std::size_t diagonal = row[0];
    row[0] = i;
    for (std::size_t j = 1; j <= b.size(); ++j) {
      const std::size_t above = row[j];
      row[j] = std::min({row[j] + 1, row[j - 1] + 1, diagonal + (a[i - 1] != b[j - 1])});
      diagonal = above;
    }
  }
  return row[b.size()];
}

std::string suggestion(const CLI::App& app, const std::string& unknown) {
  const std::string name = unknown.substr(0, unknown.find('='));
  std::string best;
  std::size_t best_distance = 3;  // more edits than this is not a typo
  for (const CLI::Option* option : app.get_options()) {
    for (const std::string& long_name : option->get_lnames()) {
      const std::size_t d = edit_distance(name, "--" + long_name);
      if (d < best_distance) {
        best_distance = d;
        best = "--" + long_name;
      }
    }
  }
  return best.empty() ? std::string() : "; did you mean '" + best + "'?";
}

}  // namespace keyframe::cli
