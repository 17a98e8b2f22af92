// Trail stage: the path sampled once for the whole clip, written as one include.
#include "keyframe/output/trail_writer.hpp"

#include <algorithm>
#include <filesystem>
#include <stdexcept>
#include <utility>

#include "keyframe/base/atomic_write.hpp"
#include "keyframe/base/number_format.hpp"

namespace keyframe {

std::vector<double> trail_times(const std::vector<double>& key_times, const FrameTiming& timing,
                                std::size_t max_points) {
  // (time, is a key's time): a key's time wins over a frame's that rounds to it.
  std::vector<std::pair<double, bool>> all;
  const std::size_t keys = key_times.size();
  for (const double t : key_times) all.emplace_back(t, true);
  if (timing.count + keys <= max_points) {
    for (std::uint64_t i = 0; i < timing.count; ++i) all.emplace_back(timing.time(i), false);
  } else {
    // Evenly in time over the frames' span, its ends exactly the first and last frame.
    const std::size_t even = std::max<std::size_t>(max_points > keys ? max_points - keys : 0, 2);
    const double first = timing.time(0), last = timing.time(timing.count - 1);
    for (std::size_t i = 0; i < even; ++i) {
      const double t = i + 1 == even ? last
                                     : first + (last - first) * static_cast<double>(i) /
                                                   static_cast<double>(even - 1);
      all.emplace_back(t, false);
    }
  }
  std::sort(all.begin(), all.end());
  const double same = kFrameCountSlack / timing.fps;
  std::vector<double> times;
  bool last_is_key = false;
  for (const auto& [t, is_key] : all) {
    if (!times.empty() && t - times.back() <= same) {
      if (is_key && !last_is_key) times.back() = t;
      last_is_key = last_is_key || is_key;
      continue;
    }
    times.push_back(t);
    last_is_key = is_key;
  }
  return times;
}

namespace {

// "#declare NAME = array[N] {\n  a,\n  b\n}\n": one value a line, so a diff of two
// trails shows which points moved.
template <typename Values, typename Append>
void append_array(std::string& out, const char* name, const Values& values, Append append) {
  out += "#declare ";
  out += name;
  out += " = array[";
  out += std::to_string(values.size());
  out += "] {\n";
  for (std::size_t i = 0; i < values.size(); ++i) {
    out += "  ";
    append(out, values[i]);
    out += i + 1 < values.size() ? ",\n" : "\n";
  }
  out += "}\n";
}

void append_count(std::string& out, const char* name, std::size_t count) {
  out += "#declare ";
  out += name;
  out += " = ";
  out += std::to_string(count);
  out += ";\n";
}

}  // namespace

std::string trail_include(const Interpolator& interpolator, const FrameTiming& timing,
                          std::size_t max_points) {
  const Track& track = interpolator.track();
  const std::vector<double> times =
      trail_times(key_passing_times(interpolator), timing, max_points);
  Sampler sampler(interpolator);
  std::vector<Vec3> points;
  points.reserve(times.size());
  for (const double t : times) points.push_back(sampler.position(t));

  std::string out;
  out +=
      "// The trail of an animation made by keyframe (--trail): its path, sampled, and its\n"
      "// keys. Every frame includes it before the template; regenerate it rather than edit it.\n";
  append_count(out, "KF_Trail_Count", points.size());
  append_array(out, "KF_Trail_Points", points, append_vector);
  append_array(out, "KF_Trail_Times", times, append_number);
  append_count(out, "KF_Trail_Key_Count", track.size());
  std::vector<Vec3> keys;
  for (std::size_t i = 0; i < track.size(); ++i) keys.push_back(track.position(i));
  append_array(out, "KF_Trail_Keys", keys, append_vector);
  append_array(out, "KF_Trail_Key_Times", track.times(), append_number);
  return out;
}

std::string trail_path(std::string_view prefix) {
  std::string path(prefix);
  path += "trail.inc";
  return path;
}

void write_trail(const std::string& prefix, const Interpolator& interpolator,
                 const FrameTiming& timing) {
  write_file_if_changed(trail_path(prefix), trail_include(interpolator, timing));
}

void remove_stale_trail(const std::string& prefix) {
  const std::string path = trail_path(prefix);
  std::error_code error;
  const std::filesystem::file_status status = std::filesystem::symlink_status(path, error);
  // Only a regular file: whatever else bears the name is not one keyframe wrote.
  if (error || !std::filesystem::is_regular_file(status)) return;
  if (!std::filesystem::remove(path, error) && error) {
    throw std::runtime_error("cannot remove the stale trail '" + path + "': " + error.message());
  }
}

}  // namespace keyframe
