// What the camera films: the members, their aim and reach, and the reach's envelope.
#include "keyframe/camera/camera_target.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace keyframe {

namespace {

// The envelope's Gaussian reaches this far each side (sigma): beyond 4 sigma lies 6e-5
// of the kernel's weight. A shortfall is spread over +-2 sigma before it is smoothed, in
// at most 8 passes, until none is more than a millionth of the reach there.
constexpr double kEnvelopeKernelReach = 4;
constexpr double kEnvelopeLiftReach = 2;
constexpr int kEnvelopeLiftPasses = 8;
constexpr double kEnvelopeTolerance = 1e-6;
// Grid points per sigma at the least, and per frame at the least.
constexpr double kEnvelopeGridPerSigma = 8;
constexpr double kEnvelopeGridPerFrame = 2;

}  // namespace

CameraTarget::CameraTarget(std::vector<TargetMember> members) : members_(std::move(members)) {
  for (std::size_t i = 0; i < members_.size(); ++i) {
    const TargetMember& m = members_[i];
    if (!m.interpolator) throw std::invalid_argument("camera target '" + m.name + "': no keys");
    if (!(m.radius > 0) || !std::isfinite(m.radius)) {
      throw std::invalid_argument("camera target '" + m.name + "': the radius must be positive");
    }
    if (!(m.weight >= 0) || !std::isfinite(m.weight)) {
      throw std::invalid_argument("camera target '" + m.name +
                                  "': the weight must be a number >= 0");
    }
    const Track& track = m.interpolator->track();
    start_ = i == 0 ? track.start_time() : std::min(start_, track.start_time());
    end_ = i == 0 ? track.end_time() : std::max(end_, track.end_time());
    if (m.weight > 0) {
      framed_.push_back(i);
      total_weight_ += m.weight;
      largest_radius_ = std::max(largest_radius_, m.radius);
    }
  }
  if (framed_.empty()) {
    throw std::invalid_argument("the camera frames no object: every weight is 0");
  }
}

CameraTarget CameraTarget::single(const Interpolator& interpolator, double radius) {
  return CameraTarget({TargetMember{"object", &interpolator, radius, 1}});
}

Vec3 CameraTarget::aim(const std::vector<Vec3>& positions) const {
  const Vec3 first = positions[framed_[0]];
  if (framed_.size() == 1) return first;
  // About the first member, so that a small group far from the origin loses nothing to
  // rounding the sum of large coordinates.
  Vec3 sum;
  for (std::size_t i : framed_) sum = sum + (positions[i] - first) * members_[i].weight;
  return first + sum * (1 / total_weight_);
}

double CameraTarget::reach(const std::vector<Vec3>& positions, Vec3 aim) const {
  if (framed_.size() == 1) return members_[framed_[0]].radius;
  double reach = 0;
  for (std::size_t i : framed_) {
    reach = std::max(reach, length(positions[i] - aim) + members_[i].radius);
  }
  return reach;
}

TargetSampler::TargetSampler(const CameraTarget& target) {
  samplers_.reserve(target.members().size());
  for (const TargetMember& m : target.members()) samplers_.emplace_back(*m.interpolator);
  positions_.resize(samplers_.size());
}

const std::vector<Vec3>& TargetSampler::positions(double t) {
  for (std::size_t i = 0; i < samplers_.size(); ++i) positions_[i] = samplers_[i].position(t);
  return positions_;
}

TimedPath aim_path(const CameraTarget& target) {
  return {target.start_time(), target.end_time(),
          [&target, sampler = TargetSampler(target)](double t) mutable {
            return target.aim(sampler.positions(t));
          }};
}

namespace {

// R on the envelope's grid (camera_target.hpp): whole steps over the clip; a clip too
// long for its smoothing gets a coarser grid (as path_smoothing.hpp's), and one shorter
// than a step two points a step apart (so that the kernel stays within 8 sigma / step
// points, at most 129), both at its larger end's reach: one lens for the whole clip.
ClipEnvelope reach_envelope(const CameraTarget& target, double sigma, double fps) {
  const double start = target.start_time();
  const double duration = target.end_time() - start;
  sigma = std::max(sigma, 1 / fps);
  const double step = std::max(1 / (kEnvelopeGridPerFrame * fps), sigma / kEnvelopeGridPerSigma);
  double intervals = std::ceil(duration / step);
  if (!(intervals <= static_cast<double>(kMaxSmoothingGridPoints))) {
    intervals = static_cast<double>(kMaxSmoothingGridPoints);
  }
  intervals = std::max(1.0, intervals);
  const double grid_step = duration >= step ? duration / intervals : step;
  const std::size_t m = static_cast<std::size_t>(intervals);
  std::vector<double> reach(m + 1);
  TargetSampler sampler(target);
  for (std::size_t j = 0; j <= m; ++j) {
    const std::vector<Vec3>& p = sampler.positions(start + static_cast<double>(j) * grid_step);
    reach[j] = target.reach(p, target.aim(p));
  }
  if (duration < step) reach.assign(2, std::max(reach[0], reach[1]));
  return ClipEnvelope(start, grid_step, sigma, reach);
}

}  // namespace

ReachEnvelope::ReachEnvelope(const CameraTarget& target, double sigma, double fps)
    : ClipEnvelope(reach_envelope(target, sigma, fps)) {}

ClipEnvelope::ClipEnvelope(double start, double step, double sigma,
                           const std::vector<double>& samples)
    : start_(start), step_(step), sigma_(sigma) {
  const long m = static_cast<long>(samples.size()) - 1;
  auto clamped = [m](long j) { return static_cast<std::size_t>(std::clamp(j, 0L, m)); };
  // The centred Gaussian. Each sum is taken about the point's own value, so that a
  // constant comes out exactly as it went in.
  const long kernel_reach = static_cast<long>(std::ceil(kEnvelopeKernelReach * sigma / step_));
  std::vector<double> weights(static_cast<std::size_t>(2 * kernel_reach + 1));
  double total = 0;
  for (long k = -kernel_reach; k <= kernel_reach; ++k) {
    const double z = static_cast<double>(k) * step_ / sigma;
    total += weights[k + kernel_reach] = std::exp(-0.5 * z * z);
  }
  // `reflected`: continued past each end by point reflection, r~(a - s) = 2 r(a) - r(a + s),
  // as the aim's path is (path_smoothing.hpp), so that a reach straight in time stays
  // straight to the ends; otherwise held there.
  const auto smoothed = [&](const std::vector<double>& in, bool reflected) {
    const auto at = [&](long i) {
      if (!reflected || (i >= 0 && i <= m)) return in[clamped(i)];
      return i < 0 ? 2 * in[0] - in[clamped(-i)] : 2 * in[m] - in[clamped(2 * m - i)];
    };
    std::vector<double> out(in.size());
    for (long j = 0; j <= m; ++j) {
      double sum = 0;
      for (long k = -kernel_reach; k <= kernel_reach; ++k) {
        sum += weights[k + kernel_reach] * (at(j + k) - in[j]);
      }
      out[j] = in[j] + sum / total;
    }
    return out;
  };
  // The Gaussian of R is R wherever R is a straight line in time (two objects flying
  // apart: no lead, no lag), and short of it only at a peak. Each pass lifts the
  // envelope there by the Gaussian of what it lacks, spread over +-2 sigma first (95 %
  // of the kernel's weight), so a shortfall shrinks twentyfold a pass: smooth, and only
  // as far above R as the peaks need.
  values_ = smoothed(samples, true);
  const long spread = static_cast<long>(std::ceil(kEnvelopeLiftReach * sigma / step_));
  std::vector<double> lack(samples.size()), lift(samples.size());
  for (int pass = 0; pass < kEnvelopeLiftPasses; ++pass) {
    bool falls_short = false;
    for (long j = 0; j <= m; ++j) {
      lack[j] = std::max(0.0, samples[j] - values_[j]);
      falls_short = falls_short || lack[j] > kEnvelopeTolerance * samples[j];
    }
    if (!falls_short) break;
    for (long j = 0; j <= m; ++j) {
      const auto first = lack.begin() + static_cast<long>(clamped(j - spread));
      const auto last = lack.begin() + static_cast<long>(clamped(j + spread)) + 1;
      lift[j] = *std::max_element(first, last);
    }
    const std::vector<double> raised = smoothed(lift, false);
    for (long j = 0; j <= m; ++j) values_[j] += raised[j];
  }
  // What the passes leave short is below a millionth: on the grid the envelope holds
  // its samples exactly (between grid points a peak, no higher than the samples' change
  // over a step, is left to the view's max(R_s, R)).
  for (long j = 0; j <= m; ++j) values_[j] = std::max(values_[j], samples[j]);
  smallest_ = *std::min_element(values_.begin(), values_.end());
}

double ClipEnvelope::at(double t) const {
  const double x = std::clamp((t - start_) / step_, 0.0, static_cast<double>(values_.size() - 1));
  const std::size_t j = std::min(values_.size() - 2, static_cast<std::size_t>(x));
  const double u = std::min(1.0, x - static_cast<double>(j));
  // a + u (b - a): exactly a where the two are equal.
  return values_[j] + u * (values_[j + 1] - values_[j]);
}

}  // namespace keyframe
