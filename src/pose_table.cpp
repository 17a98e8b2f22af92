// Writing stage: the frames and the keys as CSV tables.
#include "keyframe/pose_table.hpp"

#include <algorithm>
#include <cmath>
#include <filesystem>

#include "keyframe/number_format.hpp"
#include "keyframe/output_files.hpp"

namespace keyframe {

namespace {

void append_fields(std::string& out, std::initializer_list<double> values) {
  for (double v : values) {
    out += ',';
    append_number(out, v);
  }
}

}  // namespace

const std::string& pose_table_header() {
  static const std::string header =
      "frame,time,x,y,z,qw,qx,qy,qz,camera_x,camera_y,camera_z,look_at_x,look_at_y,look_at_z,"
      "angle,speed,angular_speed\n";
  return header;
}

void append_pose_row(std::string& out, const FrameState& frame, const MotionRates& rates) {
  const Vec3& p = frame.pose.position;
  const Quat& q = frame.pose.orientation;
  const CameraView& c = frame.camera;
  out += std::to_string(frame.index);
  append_fields(out, {frame.time, p.x, p.y, p.z, q.w, q.x, q.y, q.z, c.location.x, c.location.y,
                      c.location.z, c.look_at.x, c.look_at.y, c.look_at.z, c.angle_degrees,
                      rates.speed, rates.angular_speed});
  out += '\n';
}

std::string key_table(const Track& track, const FrameTiming& timing) {
  std::string out = "key,time,frame,x,y,z,qw,qx,qy,qz\n";
  for (std::size_t k = 0; k < track.size(); ++k) {
    // Nearest by rounding; a key after the last frame (the count rounds down) is
    // shown by the last frame.
    const double nearest = std::round((track.time(k) - timing.start) * timing.fps);
    const auto frame =
        std::min(static_cast<std::uint64_t>(std::max(nearest, 0.0)), timing.count - 1);
    const Vec3& p = track.position(k);
    const Quat& q = track.orientation(k);
    out += std::to_string(k);
    out += ',';
    append_number(out, track.time(k));
    out += ',';
    out += std::to_string(frame);
    append_fields(out, {p.x, p.y, p.z, q.w, q.x, q.y, q.z});
    out += '\n';
  }
  return out;
}

std::string table_path_clash(const std::string& path, const std::string& prefix,
                             const std::vector<RunFile>& others) {
  if (path == "-") return {};
  std::error_code error;
  if (std::filesystem::is_directory(path, error)) return "'" + path + "' is a folder";
  for (const RunFile& other : others) {
    if (!other.path.empty() && other.path != "-" && same_file(path, other.path)) {
      return "'" + path + "' would overwrite " + other.what;
    }
  }
  if (!prefix.empty() && is_frame_file_name(prefix, path)) {
    return "'" + path +
           "' is named as a frame (OUTPREFIX + digits + .pov or .png), which the run writes "
           "or removes";
  }
  return {};
}

}  // namespace keyframe
