// Sampling stage: frame index -> time -> (segment, u) -> pose.
#include "keyframe/motion/sampler.hpp"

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

Sampler::Place Sampler::locate(double t, Rates* rates) {
  const Track& track = interpolator_.track();
  const InterpolationOptions& options = interpolator_.options();
  const std::size_t last = track.size() - 1;
  const double start = track.start_time(), end = track.end_time();
  if (last == 0) return {0, 0.0, start};
  // Held before the first key and after the last: nothing moves (rates stay 0).
  const bool held = t < start || t > end;
  t = std::clamp(t, start, end);
  if (rates && !held) rates->dwhole_dt = 1;
  if (options.ease_scope == EaseScope::whole && !options.ease.is_linear()) {
    const double x = (t - start) / (end - start);
    if (rates && !held) rates->dwhole_dt = options.ease.slope(x);
    t = start + (end - start) * options.ease(x);
  }
  std::size_t segment;
  if (t < start) {
    segment = 0;  // an overshooting ease: the first segment goes on backwards
  } else if (t >= end) {
    segment = last - 1;
  } else {
    if (t < track.time(segment_)) {
      // Going back in time: not the streaming case, so a binary search will do.
      const auto& times = track.times();
      segment_ = static_cast<std::size_t>(std::upper_bound(times.begin(), times.end(), t) -
                                          times.begin()) -
                 1;
    }
    // Forward from the last segment: each key is passed once over a whole animation.
    while (t >= track.time(segment_ + 1)) ++segment_;
    segment = segment_;
  }
  const double t0 = track.time(segment), t1 = track.time(segment + 1);
  const double unclamped = (t - t0) / (t1 - t0);
  // An overshoot past either end goes on along the end segment's curve, by at most one
  // segment's parameter (as a per-segment ease may: easing.hpp). Without the bound a
  // short end segment would turn a small overshoot in time into a huge u (1e308 for a
  // segment 1e-308 s long, found by the fuzzer), and the curve would leave to infinity.
  double u = std::clamp(unclamped, kEaseLowestY, kEaseHighestY);
  if (rates) rates->du_dt = u == unclamped ? rates->dwhole_dt / (t1 - t0) : 0;
  if (options.ease_scope == EaseScope::segment && u >= 0 && u <= 1) {
    if (rates) rates->du_dt *= options.ease.slope(u);
    u = options.ease(u);
  }
  return {segment, u, t};
}

Vec3 Sampler::position_at(const Place& place) {
  const ArcLength* arc = interpolator_.arc_length();
  if (!arc) return interpolator_.position(place.segment, place.u);
  const Track& track = interpolator_.track();
  if (track.size() == 1) return track.position(0);
  const double fraction = (place.t - track.start_time()) / (track.end_time() - track.start_time());
  return arc->position(arc->total() * fraction, arc_cursor_);
}

Pose Sampler::pose(double t) {
  const Place place = locate(t);
  return {position_at(place), interpolator_.orientation(place.segment, place.u)};
}

Vec3 Sampler::position(double t) { return position_at(locate(t)); }

MotionRates Sampler::rates(double t) {
  Rates r;
  const Place place = locate(t, &r);
  const Track& track = interpolator_.track();
  if (track.size() == 1) return {};
  MotionRates out;
  if (interpolator_.arc_length()) {
    // Distance is L (t' - t_first) / T, and the curve is walked at unit speed in it.
    out.speed = interpolator_.arc_length()->total() / (track.end_time() - track.start_time()) *
                std::fabs(r.dwhole_dt);
  } else {
    out.speed = length(interpolator_.velocity(place.segment, place.u)) * std::fabs(r.du_dt);
  }
  // The relative rotation across the step, q(u - h)^-1 q(u + h), turns by 2 atan2(|v|, |w|);
  // |w| rather than w: q and -q are one rotation, and the curves may cross hemispheres.
  // With --spins a segment turns at most kMaxSpinTurns (1000) whole turns: 2e-5 of that
  // is 7 degrees, far from the half turn across the step at which it would alias.
  const double h = kRotationRateStep;
  const Quat a = interpolator_.orientation(place.segment, place.u - h);
  const Quat b = interpolator_.orientation(place.segment, place.u + h);
  const Quat relative = conjugate(a) * b;
  const double turn = 2 * std::atan2(std::sqrt(relative.x * relative.x + relative.y * relative.y +
                                               relative.z * relative.z),
                                     std::fabs(relative.w));
  out.angular_speed = turn / (2 * h) * std::fabs(r.du_dt) * (180 / kPi);
  return out;
}

std::vector<double> key_passing_times(const Interpolator& interpolator) {
  const Track& track = interpolator.track();
  const InterpolationOptions& options = interpolator.options();
  const ArcLength* arc = interpolator.arc_length();
  const bool whole = options.ease_scope == EaseScope::whole && !options.ease.is_linear();
  if (track.size() == 1 || (!whole && !arc)) return track.times();
  const double start = track.start_time(), span = track.end_time() - start;
  std::vector<double> times;
  for (std::size_t k = 0; k < track.size(); ++k) {
    // The key's share y of the clock the curves see: of the distance (a path of no
    // length stands still: its keys' times will do), or of the time.
    const double y = arc && arc->total() > 0 ? arc->key_distance(k) / arc->total()
                                             : (track.time(k) - start) / span;
    if (!whole) {
      times.push_back(start + span * y);
      continue;
    }
    // Every x with ease(x) = y: a sign change of ease(x) - y between two scan points is
    // bisected; a scan point that hits y exactly is one too. The ends are exact
    // (ease(0) = 0, ease(1) = 1), so the first and last keys are found at the ends.
    const auto f = [&](double x) { return options.ease(x) - y; };
    double a = 0, fa = f(0);
    if (fa == 0) times.push_back(start);
    for (int i = 1; i <= kPassingScan; ++i) {
      const double b = static_cast<double>(i) / kPassingScan, fb = f(b);
      if (fb == 0) {
        times.push_back(start + span * b);
      } else if ((fa < 0) != (fb < 0) && fa != 0) {
        double lo = a, hi = b;
        for (int step = 0; step < 60; ++step) {
          const double mid = (lo + hi) / 2;
          if ((f(mid) < 0) == (fa < 0)) {
            lo = mid;
          } else {
            hi = mid;
          }
        }
        times.push_back(start + span * (lo + hi) / 2);
      }
      a = b;
      fa = fb;
    }
  }
  std::sort(times.begin(), times.end());
  return times;
}

}  // namespace keyframe
