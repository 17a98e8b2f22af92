// Sampling stage: frame index -> time -> (segment, u) -> pose.
#include "keyframe/sampler.hpp"

#include <algorithm>
#include <cmath>

namespace keyframe {

double unlimited_frame_count(double start, double end, double fps) {
  return std::floor((end - start) * fps + kFrameCountSlack) + 1;
}

std::optional<FrameTiming> frame_timing(double start, double end, double fps,
                                        std::uint64_t max_frames) {
  const double count = unlimited_frame_count(start, end, fps);
  // Compared as doubles: a count beyond 2^64 must not wrap when converted.
  if (!(count >= 1) || count > static_cast<double>(max_frames)) return std::nullopt;
  return FrameTiming{start, fps, static_cast<std::uint64_t>(count)};
}

Sampler::Place Sampler::locate(double t) {
  const Track& track = interpolator_.track();
  const std::size_t last = track.size() - 1;
  if (last == 0 || t <= track.start_time()) return {0, 0.0};
  if (t >= track.end_time()) return {last - 1, 1.0};
  if (t < track.time(segment_)) {
    // Going back in time: not the streaming case, so a binary search will do.
    const auto& times = track.times();
    segment_ =
        static_cast<std::size_t>(std::upper_bound(times.begin(), times.end(), t) - times.begin()) -
        1;
  }
  // Forward from the last segment: each key is passed once over a whole animation.
  while (t >= track.time(segment_ + 1)) ++segment_;
  const double t0 = track.time(segment_), t1 = track.time(segment_ + 1);
  return {segment_, (t - t0) / (t1 - t0)};
}

Pose Sampler::pose(double t) {
  const Place place = locate(t);
  return interpolator_.evaluate(place.segment, place.u);
}

Vec3 Sampler::position(double t) {
  const Place place = locate(t);
  return interpolator_.position(place.segment, place.u);
}

}  // namespace keyframe
