// The frames and the keys as CSV tables (--poses, --keys): for plots, spreadsheets and
// other tools. Every number is written as in the scenes (number_format.hpp), so a
// table's values are the scenes' own.
#pragma once

#include <cstdint>
#include <deque>
#include <string>
#include <vector>

#include "keyframe/camera/frame_state.hpp"
#include "keyframe/input/track.hpp"
#include "keyframe/load/planned_animation.hpp"
#include "keyframe/motion/sampler.hpp"

namespace keyframe {

// The header line of the pose table, with its newline (a scene file's table starts
// with a column `object`, its NAME, and has a row a frame an object):
// frame,time,x,y,z,qw,qx,qy,qz,camera_x,camera_y,camera_z,look_at_x,look_at_y,look_at_z,
// angle,speed,angular_speed
// time in s; x..z the object's position; qw..qz its unit orientation (KF_Orientation);
// camera_* its location, look_at_* where it looks, angle its horizontal field of view in
// degrees; speed in units/s and angular_speed in degrees/s (Sampler::rates).
std::string pose_table_header(bool named_objects);

// Appends one frame's rows, each with its newline: one an object, each first naming it
// when `named` (the scene file's objects) is given. `rates`: each object's.
void append_pose_rows(std::string& out, const FrameState& frame,
                      const std::vector<MotionRates>& rates,
                      const std::deque<PlannedObject>* named);
// One object's row of a frame, without its name.
void append_pose_row(std::string& out, const FrameState& frame, std::size_t object,
                     const MotionRates& rates);

// The whole key table, header first (for a scene file, an `object` column first and
// each object's keys in turn):
// key,time,frame,x,y,z,qw,qx,qy,qz
// key counts from 0 in file order; frame is the frame nearest the key's time (the last
// frame for a key past it: the count is rounded down); qw..qz the key's orientation.
std::string key_table(const std::deque<PlannedObject>& objects, const FrameTiming& timing,
                      bool named_objects);
// One track's rows, each first naming it when `name` is given.
void append_key_rows(std::string& out, const Track& track, const FrameTiming& timing,
                     const std::string* name);

}  // namespace keyframe
