// Writing stage: the frames and the keys as CSV tables.
#include "keyframe/output/pose_table.hpp"

#include <algorithm>
#include <cmath>

#include "keyframe/base/number_format.hpp"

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

}  // namespace keyframe
