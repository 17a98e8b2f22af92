// The frames and the keys as CSV tables (--poses, --keys): for plots, spreadsheets and
// other tools. Every number is written as in the scenes (number_format.hpp), so a
// table's values are the scenes' own.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "keyframe/camera/frame_state.hpp"
#include "keyframe/input/track.hpp"
#include "keyframe/motion/sampler.hpp"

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

}  // namespace keyframe
