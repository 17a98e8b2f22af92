// What the camera films: one object, or a group of them (docs/camera.md, "Several
// objects"). Each member has its own keys, a bounding sphere about its origin and a
// weight. From the members' positions at one time:
// - the aim c = sum w_i p_i / sum w_i over the framed members (weight > 0): the point
//   the camera looks at, pulled toward the heavier members;
// - the reach R = max_i |p_i - c| + r_i over the framed members: the radius about c of
//   the sphere that holds every framed member's sphere, which the lens frames.
// A member of weight 0 is in the scene but not framed. With one framed member c is its
// origin and R its radius, exactly: the one-object case computes what it always did.
#pragma once

#include <cstddef>
#include <string>
#include <vector>

#include "keyframe/base/math.hpp"
#include "keyframe/camera/path_smoothing.hpp"
#include "keyframe/motion/interpolate.hpp"
#include "keyframe/motion/sampler.hpp"

namespace keyframe {

struct TargetMember {
  std::string name;  // for messages ("glider")
  // Its keys; outside its first..last key it holds its end pose (the Sampler does that).
  const Interpolator* interpolator = nullptr;
  double radius = 1;  // its bounding sphere about its origin, > 0
  double weight = 1;  // its pull on the aim; 0: not framed (but it is still in the scene)
};

class CameraTarget {
 public:
  // At least one member of weight > 0, every weight finite and >= 0, every radius > 0,
  // every interpolator given; else std::invalid_argument.
  explicit CameraTarget(std::vector<TargetMember> members);
  // The one-object case, named "object".
  static CameraTarget single(const Interpolator& interpolator, double radius);

  const std::vector<TargetMember>& members() const { return members_; }
  // The members of weight > 0, in members() order.
  const std::vector<std::size_t>& framed() const { return framed_; }
  bool is_group() const { return framed_.size() > 1; }
  double largest_radius() const { return largest_radius_; }  // of the framed members

  double start_time() const { return start_; }  // the earliest first key of any member
  double end_time() const { return end_; }      // the latest last key

  // From the members' positions at one time (positions[i] member i's, in members()
  // order): the aim and the reach above.
  Vec3 aim(const std::vector<Vec3>& positions) const;
  double reach(const std::vector<Vec3>& positions, Vec3 aim) const;

 private:
  std::vector<TargetMember> members_;
  std::vector<std::size_t> framed_;
  double total_weight_ = 0, largest_radius_ = 0;
  double start_ = 0, end_ = 0;
};

// Every member's position at increasing times (one Sampler each, so the cost is that of
// sampling the members). Earlier times work too, as for the Sampler.
class TargetSampler {
 public:
  explicit TargetSampler(const CameraTarget& target);
  const std::vector<Vec3>& positions(double t);

 private:
  std::vector<Sampler> samplers_;
  std::vector<Vec3> positions_;
};

// The aim's path over the clip, as the smoothing (path_smoothing.hpp) and the follow and
// chase plans read it.
TimedPath aim_path(const CameraTarget& target);

// The group's reach planned over the clip, smooth and without lag: R sampled on a grid
// over [start, end] of step max(1 / (2 fps), sigma / 8) (at most kMaxSmoothingGridPoints
// points: a longer clip gets a coarser grid), then the centred Gaussian of sigma (cut at
// 4 sigma; R continued past the ends by point reflection, as the aim's path is), linear
// between grid points. The Gaussian of R is R wherever R is straight in time, so a group
// flying apart is framed at its size, neither ahead of it nor behind; it falls short
// only about a peak of R, where passes of a lift (the shortfall, spread over +-2 sigma
// and smoothed by the same Gaussian, added) raise it to within a millionth, and then to
// R itself on the grid. Between grid points a view frames max(R_s, R)
// (frame_radius()), so every sphere is whole in view everywhere. A constant R gives
// exactly R.
//
// ClipEnvelope is that planning for any quantity sampled on such a grid (the reach, and
// the share of the group's sphere the lens needs, camera.hpp): the Gaussian of the
// samples, lifted where it falls short of them.
class ClipEnvelope {
 public:
  // samples[j] at start + j step, at least two; sigma > 0 (seconds).
  ClipEnvelope(double start, double step, double sigma, const std::vector<double>& samples);

  double at(double t) const;  // t is held to the grid
  double smallest() const { return smallest_; }
  double grid_step() const { return step_; }
  double sigma() const { return sigma_; }
  std::size_t size() const { return values_.size(); }
  double time(std::size_t j) const { return start_ + static_cast<double>(j) * step_; }

 private:
  double start_ = 0, step_ = 1, sigma_ = 1;
  std::vector<double> values_;  // at start_ + j step_
  double smallest_ = 0;
};

class ReachEnvelope : public ClipEnvelope {
 public:
  // sigma > 0 (seconds), fps > 0.
  ReachEnvelope(const CameraTarget& target, double sigma, double fps);
};

}  // namespace keyframe
