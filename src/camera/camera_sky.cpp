// The camera's sky, carried from frame to frame.
#include "keyframe/camera/camera_sky.hpp"

#include <cmath>

namespace keyframe {

namespace {

// World up is used as the sky where the view is at least this far from vertical.
const double kLevelSine = std::sin(degrees_to_radians(30));

// v made perpendicular to the unit direction w.
Vec3 perpendicular(Vec3 v, Vec3 w) { return v - w * dot(v, w); }

// Rodrigues' rotation of v, perpendicular to the unit axis w, by `angle` about w.
Vec3 rotated(Vec3 v, Vec3 w, double angle) {
  return v * std::cos(angle) + cross(w, v) * std::sin(angle);
}

}  // namespace

Vec3 SkyKeeper::next(double t, Vec3 location, Vec3 look_at) {
  const Vec3 world_up{0, 1, 0};
  const Vec3 w = normalized(look_at - location);
  const Vec3 level = perpendicular(world_up, w);  // its length: the sine from vertical
  const double level_sine = length(level);
  const double elapsed = started_ ? t - time_ : 0;
  time_ = t;
  // The last up, carried to the new view: the least roll that keeps it perpendicular
  // (straight up or down at the start, world up has no direction on screen: +z has).
  Vec3 carried = started_ ? perpendicular(up_, w) : level;
  if (length(carried) < 1e-3) carried = level_sine > 1e-3 ? level : perpendicular({0, 0, 1}, w);
  carried = normalized(carried);
  started_ = true;
  if (level_sine < kLevelSine) {
    up_ = carried;
    level_ = false;
    return up_;
  }
  // Level enough for world up. The roll from it is carried as an angle while the view
  // stays level (carrying the vector would add the roll of its turns), measured
  // afresh on coming out of the steep zone, and brought back to 0 at kSkyRollRate.
  const Vec3 target = normalized(level);
  if (!level_) roll_ = std::atan2(dot(cross(target, carried), w), dot(target, carried));
  level_ = true;
  const double allowed = kSkyRollRate * elapsed;
  roll_ = std::fabs(roll_) <= allowed ? 0 : roll_ - std::copysign(allowed, roll_);
  if (roll_ == 0) {
    up_ = target;
    return world_up;
  }
  up_ = normalized(rotated(target, w, roll_));
  return up_;
}

}  // namespace keyframe
