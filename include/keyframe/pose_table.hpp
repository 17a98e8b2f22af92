// The frames and the keys as CSV tables (--poses, --keys): for plots, spreadsheets and
// other tools. Every number is written as in the scenes (number_format.hpp), so a
// table's values are the scenes' own.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "keyframe/sampler.hpp"
#include "keyframe/scene_writer.hpp"
#include "keyframe/track.hpp"

namespace keyframe {

// The header line of the pose table, with its newline:
// frame,time,x,y,z,qw,qx,qy,qz,camera_x,camera_y,camera_z,look_at_x,look_at_y,look_at_z,
// angle,speed,angular_speed
// time in s; x..z the object's position; qw..qz its unit orientation (KF_Orientation);
// camera_* its location, look_at_* where it looks, angle its horizontal field of view in
// degrees; speed in units/s and angular_speed in degrees/s (Sampler::rates).
const std::string& pose_table_header();

// Appends one frame's row, with its newline.
void append_pose_row(std::string& out, const FrameState& frame, const MotionRates& rates);

// The whole key table, header first:
// key,time,frame,x,y,z,qw,qx,qy,qz
// key counts from 0 in file order; frame is the frame nearest the key's time (the last
// frame for a key past it: the count is rounded down); qw..qz the key's orientation.
std::string key_table(const Track& track, const FrameTiming& timing);

// A file of the run that a table must not replace.
struct RunFile {
  std::string path;
  std::string what;  // "the keyframe file", "the template", ...
};

// Why a table (or another output of the run, the glTF asset) cannot be written to
// `path` ("-" always can), or "" when it can: `path` is a folder, names one of
// `others`, or names a frame of `prefix` (which the run writes, or removes as stale;
// no frame with an empty prefix).
std::string table_path_clash(const std::string& path, const std::string& prefix,
                             const std::vector<RunFile>& others);

}  // namespace keyframe
