// The `frame` camera: the object's smoothed path at one strength for the clip.
#include "keyframe/camera/camera_follow.hpp"

#include <algorithm>

namespace keyframe {

FollowPlan::FollowPlan(const TimedPath& path, double distance, Vec3 direction, double sigma)
    : direction_(direction), distance_(distance) {
  // A still (one key) or no smoothing asked for: the rigid camera.
  if (!(sigma > 0) || !(path.end > path.start)) return;
  smoothed_.emplace(path, sigma);
  strength_ = 1;
  // The two bounds of camera_follow.hpp; a path that never leaves its straight line
  // (offset 0) needs neither.
  if (smoothed_->largest_offset() > 0) {
    strength_ = std::min(strength_, kFollowReach * distance / smoothed_->largest_offset());
  }
  if (smoothed_->largest_offset_rate() > 0) {
    strength_ = std::min(strength_, kFollowTurnRate * (1 - kFollowReach) * distance /
                                        smoothed_->largest_offset_rate());
  }
}

double FollowPlan::smoothing_offset(double t, Vec3 object_position) const {
  return smoothed_ ? length(smoothed_->position(t) - object_position) : 0;
}

void FollowPlan::hold_views_within_reach(double largest_view_offset) {
  if (strength_ * largest_view_offset > kFollowViewReach * distance_) {
    strength_ = kFollowViewReach * distance_ / largest_view_offset;
  }
}

Vec3 FollowPlan::location(double t, Vec3 object_position, double distance) const {
  const Vec3 offset = direction_ * distance;  // D d
  if (!smoothed_ || strength_ == 0) return object_position + offset;
  return object_position + offset + (smoothed_->position(t) - object_position) * strength_;
}

}  // namespace keyframe
