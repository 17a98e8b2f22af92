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

std::string pose_table_header(bool named_objects) {
  return std::string(named_objects ? "object," : "") +
         "frame,time,x,y,z,qw,qx,qy,qz,camera_x,camera_y,camera_z,look_at_x,look_at_y,look_at_z,"
         "angle,speed,angular_speed\n";
}

void append_pose_rows(std::string& out, const FrameState& frame,
                      const std::vector<MotionRates>& rates,
                      const std::deque<PlannedObject>* named) {
  for (std::size_t i = 0; i < frame.poses.size(); ++i) {
    if (named) {
      out += (*named)[i].name;
      out += ',';
    }
    append_pose_row(out, frame, i, rates[i]);
  }
}

void append_pose_row(std::string& out, const FrameState& frame, std::size_t object,
                     const MotionRates& rates) {
  const Vec3& p = frame.poses[object].position;
  const Quat& q = frame.poses[object].orientation;
  const CameraView& c = frame.camera;
  out += std::to_string(frame.index);
  append_fields(out, {frame.time, p.x, p.y, p.z, q.w, q.x, q.y, q.z, c.location.x, c.location.y,
                      c.location.z, c.look_at.x, c.look_at.y, c.look_at.z, c.angle_degrees,
                      rates.speed, rates.angular_speed});
  out += '\n';
}

std::string key_table(const std::deque<PlannedObject>& objects, const FrameTiming& timing,
                      bool named_objects) {
  std::string out = named_objects ? "object," : "";
  out += "key,time,frame,x,y,z,qw,qx,qy,qz\n";
  for (const PlannedObject& object : objects) {
    append_key_rows(out, *object.track, timing, named_objects ? &object.name : nullptr);
  }
  return out;
}

void append_key_rows(std::string& out, const Track& track, const FrameTiming& timing,
                     const std::string* name) {
  for (std::size_t k = 0; k < track.size(); ++k) {
    // Nearest by rounding; a key after the last frame (the count rounds down) is
    // shown by the last frame.
    const double nearest = std::round((track.time(k) - timing.start) * timing.fps);
    const auto frame =
        std::min(static_cast<std::uint64_t>(std::max(nearest, 0.0)), timing.count - 1);
    const Vec3& p = track.position(k);
    const Quat& q = track.orientation(k);
    if (name) out += *name + ',';
    out += std::to_string(k);
    out += ',';
    append_number(out, track.time(k));
    out += ',';
    out += std::to_string(frame);
    append_fields(out, {p.x, p.y, p.z, q.w, q.x, q.y, q.z});
    out += '\n';
  }
}

}  // namespace keyframe
