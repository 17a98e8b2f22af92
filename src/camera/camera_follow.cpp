// The `frame` camera: the object's smoothed path at one strength for the clip.
#include "keyframe/camera/camera_follow.hpp"

#include <algorithm>

namespace keyframe {

FollowPlan::FollowPlan(const Interpolator& interpolator, double distance, Vec3 direction,
                       double sigma)
    : offset_(direction * distance), distance_(distance) {
  // A still (one key) or no smoothing asked for: the rigid camera.
  if (!(sigma > 0) || interpolator.track().size() < 2) return;
  smoothed_.emplace(interpolator, sigma);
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

Vec3 FollowPlan::location(double t, Vec3 object_position) const {
  if (!smoothed_ || strength_ == 0) return object_position + offset_;
  return object_position + offset_ + (smoothed_->position(t) - object_position) * strength_;
}

}  // namespace keyframe
