// The camera's sky: which way is up on screen, carried from frame to frame so that it
// never flips.
//
// Where the view is at least 30 degrees from vertical, up is world up (+y, no roll),
// and the frame says `sky <0, 1, 0>`. Nearer vertical, world up says little (straight
// down it says nothing, and its projection swings round with the smallest change of
// view), so there the up vector of the last frame is carried over: made
// perpendicular to the new view, the smallest roll that keeps it valid. Coming out of
// that zone with a roll, the camera rolls back to world up at most kSkyRollRate.
// The first frame starts from world up, or from +z if it looks straight up or down.
#pragma once

#include "keyframe/base/math.hpp"

namespace keyframe {

constexpr double kSkyRollRate = degrees_to_radians(60);  // radians a second

class SkyKeeper {
 public:
  // The sky for a view at time t (increasing from call to call).
  Vec3 next(double t, Vec3 location, Vec3 look_at);

 private:
  bool started_ = false;
  double time_ = 0;
  Vec3 up_;             // last view's up, unit, perpendicular to its direction
  bool level_ = false;  // the last view was level enough for world up
  double roll_ = 0;     // and its up was world up rolled by this, radians
};

}  // namespace keyframe
