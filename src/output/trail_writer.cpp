// Trail stage: each path sampled once for the whole clip, written as one include.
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

// "array[N] {\n  a,\n  b\n}": one value a line, so a diff of two trails shows which
// points moved; `indent` before each line but the first, for an array inside another.
template <typename Values, typename Append>
void append_values(std::string& out, const std::string& indent, const Values& values,
                   Append append) {
  out += "array[";
  out += std::to_string(values.size());
  out += "] {\n";
  for (std::size_t i = 0; i < values.size(); ++i) {
    out += indent + "  ";
    append(out, values[i]);
    out += i + 1 < values.size() ? ",\n" : "\n";
  }
  out += indent + "}";
}

// "#declare NAME = array[N] {...}\n".
template <typename Values, typename Append>
void append_array(std::string& out, const char* name, const Values& values, Append append) {
  out += "#declare ";
  out += name;
  out += " = ";
  append_values(out, "", values, append);
  out += "\n";
}

void append_count(std::string& out, const char* name, std::size_t count) {
  out += "#declare ";
  out += name;
  out += " = ";
  out += std::to_string(count);
  out += ";\n";
}

// One object's trail: its path at trail_times(), and its keys.
struct ObjectTrail {
  std::vector<double> times;
  std::vector<Vec3> points;
  std::vector<Vec3> keys;
  std::vector<double> key_times;
};

ObjectTrail sample_trail(const Interpolator& interpolator, const FrameTiming& timing,
                         std::size_t max_points) {
  ObjectTrail trail;
  trail.times = trail_times(key_passing_times(interpolator), timing, max_points);
  Sampler sampler(interpolator);
  trail.points.reserve(trail.times.size());
  for (const double t : trail.times) trail.points.push_back(sampler.position(t));
  const Track& track = interpolator.track();
  for (std::size_t i = 0; i < track.size(); ++i) trail.keys.push_back(track.position(i));
  trail.key_times = track.times();
  return trail;
}

// "#declare NAME = array[objects] { array[n] {...}, ... }\n": one array an object, its
// trail's `part`.
template <typename Values, typename Append>
void append_per_object(std::string& out, const char* name, const std::vector<ObjectTrail>& trails,
                       Values ObjectTrail::*part, Append append) {
  out += "#declare ";
  out += name;
  out += " = array[";
  out += std::to_string(trails.size());
  out += "] {\n";
  for (std::size_t i = 0; i < trails.size(); ++i) {
    out += "  ";
    append_values(out, "  ", trails[i].*part, append);
    out += i + 1 < trails.size() ? ",\n" : "\n";
  }
  out += "}\n";
}

}  // namespace

std::string trail_include(const Interpolator& interpolator, const FrameTiming& timing,
                          std::size_t max_points) {
  const ObjectTrail trail = sample_trail(interpolator, timing, max_points);
  std::string out;
  out +=
      "// The trail of an animation made by keyframe (--trail): its path, sampled, and its\n"
      "// keys. Every frame includes it before the template; regenerate it rather than edit it.\n";
  append_count(out, "KF_Trail_Count", trail.points.size());
  append_array(out, "KF_Trail_Points", trail.points, append_vector);
  append_array(out, "KF_Trail_Times", trail.times, append_number);
  append_count(out, "KF_Trail_Key_Count", trail.keys.size());
  append_array(out, "KF_Trail_Keys", trail.keys, append_vector);
  append_array(out, "KF_Trail_Key_Times", trail.key_times, append_number);
  return out;
}

std::string scene_trail_include(const std::deque<PlannedObject>& objects, const FrameTiming& timing,
                                std::size_t max_points) {
  // The objects share the points that one object may have: every frame parses them all
  // (100 objects of 4096 points each took POV-Ray 30 s a frame to parse).
  const std::size_t each =
      std::max<std::size_t>(max_points / std::max<std::size_t>(objects.size(), 1), 2);
  std::vector<ObjectTrail> trails;
  std::vector<std::string> names, positions;
  for (const PlannedObject& object : objects) {
    trails.push_back(sample_trail(*object.interpolator, timing, each));
    names.push_back("\"" + object.name + "\"");
    positions.push_back("KF_" + object.name + "_Position");
  }
  const auto append_text = [](std::string& out, const std::string& text) { out += text; };
  std::string out;
  out +=
      "// The trails of a scene made by keyframe (--trail): each object's path, sampled, and\n"
      "// its keys, in the scene file's order. Every frame includes it before the template;\n"
      "// regenerate it rather than edit it.\n";
  append_count(out, "KF_Trails", trails.size());
  append_array(out, "KF_Trails_Name", names, append_text);
  out += "// Where each object is in the frame that includes this file, which declares it first.\n";
  append_array(out, "KF_Trails_Position", positions, append_text);
  append_per_object(out, "KF_Trails_Points", trails, &ObjectTrail::points, append_vector);
  append_per_object(out, "KF_Trails_Times", trails, &ObjectTrail::times, append_number);
  append_per_object(out, "KF_Trails_Keys", trails, &ObjectTrail::keys, append_vector);
  append_per_object(out, "KF_Trails_Key_Times", trails, &ObjectTrail::key_times, append_number);
  return out;
}

std::string trail_include(const PlannedAnimation& plan, std::size_t max_points) {
  if (!plan.scene.named_objects)
    return trail_include(*plan.objects.front().interpolator, plan.timing, max_points);
  return scene_trail_include(plan.objects, plan.timing, max_points);
}

std::string trail_path(std::string_view prefix) {
  std::string path(prefix);
  path += "trail.inc";
  return path;
}

void write_trail(const std::string& prefix, const PlannedAnimation& plan) {
  write_file_if_changed(trail_path(prefix), trail_include(plan));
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
