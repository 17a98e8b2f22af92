// frame_times_check DIR PREFIX KEYS.key FPS_NUMERATOR FPS_DENOMINATOR [SUBFRAMES SHUTTER]
//
// Frame i is at t_0 + i / fps, computed from i: checks that every frame DIR/PREFIX<i>.pov
// declares that time in KF_Time, and in KF_Position the linear interpolation of the keys
// (KEYS.key: t, x, y, z first on each line) at that time, both computed here in long
// double from the exact rate NUMERATOR / DENOMINATOR (2997 / 100 for 29.97 fps), not
// from keyframe's code. Also the frame count, floor((t_last - t_0) fps) + 1. With
// SUBFRAMES (keyframe --motion-blur N --shutter S), every sub-frame scene
// PREFIX<i>_sKK.pov too, at t_i + S (2k + 1 - N) / (2 N fps).
//
// The scenes hold 10 decimals, so a written number may be 5e-11 from the double it
// rounds, and that double an ulp or two from the exact value: the limits are 5e-11 plus
// four ulps of the number (and for a position, its speed times four ulps of the time).
// A time summed frame by frame from 1/fps drifts past them within a long clip far from
// t = 0 (1.5e-9 s after 3000 frames at t = 10000, where an ulp is 1.8e-12). Prints the
// largest errors found.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <iostream>
#include <limits>
#include <sstream>
#include <string>
#include <vector>

#include "checker.hpp"

namespace {

struct Key {
  long double t, x, y, z;
};

[[noreturn]] void fail(const std::string& message) {
  std::cerr << "frame_times_check: " << message << '\n';
  std::exit(1);
}

std::vector<Key> read_keys(const std::string& path) {
  std::ifstream in(path);
  if (!in) fail("cannot read " + path);
  std::vector<Key> keys;
  std::string line;
  while (std::getline(in, line)) {
    line = line.substr(0, line.find('#'));
    for (char& c : line) {
      if (c == ',') c = ' ';
    }
    std::istringstream fields(line);
    std::string t, x, y, z;
    if (!(fields >> t >> x >> y >> z)) continue;
    keys.push_back({std::strtold(t.c_str(), nullptr), std::strtold(x.c_str(), nullptr),
                    std::strtold(y.c_str(), nullptr), std::strtold(z.c_str(), nullptr)});
  }
  if (keys.size() < 2) fail(path + " has fewer than two keys");
  return keys;
}

// The numbers of "#declare NAME = <...>;" or "#declare NAME = x;" in the scene, as
// written (long double: the text, not a double read from it).
std::vector<long double> declared(const std::string& text, const std::string& name,
                                  const std::string& scene) {
  const std::string mark = "\n#declare " + name + " = ";
  const std::size_t at = text.find(mark);
  if (at == std::string::npos) fail(scene + " declares no " + name);
  std::string value = text.substr(at + mark.size(), text.find(';', at) - at - mark.size());
  for (char& c : value) {
    if (c == '<' || c == '>' || c == ',') c = ' ';
  }
  std::istringstream in(value);
  std::vector<long double> numbers;
  std::string word;
  while (in >> word) numbers.push_back(std::strtold(word.c_str(), nullptr));
  return numbers;
}

std::string read_file(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) fail("cannot read " + path);
  std::ostringstream text;
  text << in.rdbuf();
  return "\n" + text.str();
}

// Four ulps of a double of magnitude |v|, plus the 10 decimals' rounding.
long double limit(long double v) {
  const double d = static_cast<double>(std::fabs(v));
  return 5e-11L + 4 * static_cast<long double>(std::nextafter(d, INFINITY) - d);
}

}  // namespace

int main(int argc, char** argv) {
  const keyframe::test::Checker checker{
      "frame_times_check", "DIR PREFIX KEYS.key FPS_NUMERATOR FPS_DENOMINATOR [SUBFRAMES SHUTTER]"};
  checker.expect_arguments(argc, {5, 7});
  const std::string dir = argv[1], prefix = argv[2];
  const long double numerator = checker.long_number(argv[4], "FPS_NUMERATOR");
  const long double denominator = checker.long_number(argv[5], "FPS_DENOMINATOR");
  const int subframes = argc == 8 ? checker.whole(argv[6], "SUBFRAMES") : 0;
  const long double shutter = argc == 8 ? checker.long_number(argv[7], "SHUTTER") : 0;
  const std::vector<Key> keys = read_keys(argv[3]);

  const long double t0 = keys.front().t, t_last = keys.back().t;
  // (t_last - t_0) fps, exactly for times and rates of few decimals.
  const auto count =
      static_cast<unsigned long>(std::floor((t_last - t0) * numerator / denominator + 1e-9L) + 1);
  const int digits = std::max(4, static_cast<int>(std::to_string(count - 1).size()));

  // p(t): the keys' linear interpolation; `segment` walks forward as t does.
  std::size_t segment = 0;
  const auto position = [&](long double t) {
    while (segment + 2 < keys.size() && t >= keys[segment + 1].t) ++segment;
    while (segment > 0 && t < keys[segment].t) --segment;
    const Key& a = keys[segment];
    const Key& b = keys[segment + 1];
    const long double u = std::clamp((t - a.t) / (b.t - a.t), 0.0L, 1.0L);
    return std::vector<long double>{a.x + u * (b.x - a.x), a.y + u * (b.y - a.y),
                                    a.z + u * (b.z - a.z)};
  };
  // The segment's velocity, |dp/dt| per axis: the double of t is up to a few ulps from t
  // (its limit, less the decimals), and p moves that much times this.
  const auto speed = [&](int axis) {
    const Key& a = keys[segment];
    const Key& b = keys[segment + 1];
    const long double d[] = {b.x - a.x, b.y - a.y, b.z - a.z};
    return std::fabs(d[axis] / (b.t - a.t));
  };
  long double worst_time = 0, worst_position = 0;
  unsigned long scenes = 0;
  const auto check = [&](const std::string& scene, long double t) {
    const std::string text = read_file(dir + "/" + scene);
    const long double written = declared(text, "KF_Time", scene).at(0);
    const long double error = std::fabs(written - t);
    worst_time = std::max(worst_time, error);
    if (error > limit(t)) {
      char message[256];
      std::snprintf(message, sizeof message,
                    "%s: KF_Time is %.12Lf, t_0 + i / fps is %.12Lf (%.3Lg off)", scene.c_str(),
                    written, t, written - t);
      fail(message);
    }
    const std::vector<long double> p = position(t), got = declared(text, "KF_Position", scene);
    for (int c = 0; c < 3; ++c) {
      const long double e = std::fabs(got.at(c) - p[c]);
      worst_position = std::max(worst_position, e);
      if (e > limit(p[c]) + speed(c) * (limit(t) - 5e-11L)) {
        char message[256];
        std::snprintf(
            message, sizeof message,
            "%s: KF_Position's %c is %.12Lf, the keys' interpolation at t_0 + i / fps is %.12Lf",
            scene.c_str(), "xyz"[c], got.at(c), p[c]);
        fail(message);
      }
    }
    ++scenes;
  };
  // The number n in `width` digits, zero-padded.
  const auto padded = [](unsigned long n, std::size_t width) {
    const std::string digits_of_n = std::to_string(n);
    return std::string(width > digits_of_n.size() ? width - digits_of_n.size() : 0, '0') +
           digits_of_n;
  };
  for (unsigned long i = 0; i < count; ++i) {
    const std::string name = prefix + padded(i, static_cast<std::size_t>(digits));
    const long double t = t0 + static_cast<long double>(i) * denominator / numerator;
    check(name + ".pov", t);
    for (int k = 0; k < subframes; ++k) {
      check(name + "_s" + padded(static_cast<unsigned long>(k), 2) + ".pov",
            t + shutter * (2 * k + 1 - subframes) * denominator / (2 * subframes * numerator));
    }
  }
  const std::string beyond = prefix + padded(count, static_cast<std::size_t>(digits)) + ".pov";
  if (std::ifstream(dir + "/" + beyond))
    fail(beyond + " exists: more frames than " + std::to_string(count));
  std::printf(
      "frame_times_check: %lu frames at %s/%s fps, %lu scenes: KF_Time within %.3Lg s and "
      "KF_Position within %.3Lg of the exact values (the 10 decimals round by up to 5e-11)\n",
      count, argv[4], argv[5], scenes, worst_time, worst_position);
  return 0;
}
