// Reading a frame's declared numbers back from its text, as POV-Ray would see them,
// for the checks that compare keyframe's other outputs with its scenes.
#pragma once

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

namespace keyframe::test {

// The numbers of "<x, y, z>", "<w, x, y, z>" or "x;" in `text`.
inline std::vector<double> numbers_in(std::string text) {
  for (char& c : text) {
    if (c == '<' || c == '>' || c == ',' || c == ';') c = ' ';
  }
  std::istringstream in(text);
  std::vector<double> out;
  double v;
  while (in >> v) out.push_back(v);
  return out;
}

// Every "#declare NAME = value;" line of the file at `path`: NAME -> its numbers.
inline std::map<std::string, std::vector<double>> read_declarations(const std::string& path) {
  std::ifstream in(path);
  std::string line;
  std::map<std::string, std::vector<double>> declared;
  const std::string prefix = "#declare ";
  while (std::getline(in, line)) {
    if (line.compare(0, prefix.size(), prefix) != 0) continue;
    const std::size_t equals = line.find(" = ");
    if (equals == std::string::npos) continue;
    declared[line.substr(prefix.size(), equals - prefix.size())] =
        numbers_in(line.substr(equals + 3));
  }
  return declared;
}

// The frames DIR/PREFIX<digits>.pov, in frame order.
inline std::vector<std::filesystem::path> frame_files(const std::filesystem::path& dir,
                                                      const std::string& prefix) {
  std::vector<std::filesystem::path> paths;
  for (const auto& entry : std::filesystem::directory_iterator(dir)) {
    const std::string name = entry.path().filename().string();
    if (name.size() > prefix.size() + 4 && name.compare(0, prefix.size(), prefix) == 0 &&
        name.substr(name.size() - 4) == ".pov" &&
        name.find_first_not_of("0123456789", prefix.size()) == name.size() - 4) {
      paths.push_back(entry.path());
    }
  }
  std::sort(paths.begin(), paths.end());
  return paths;
}

}  // namespace keyframe::test
