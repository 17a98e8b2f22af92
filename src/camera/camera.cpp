// Camera stage: the plan for the clip, then each frame's location, aim, lens and sky.
#include "keyframe/camera/camera.hpp"

#include <algorithm>
#include <cmath>
#include <string>

#include "keyframe/base/number_format.hpp"
#include "keyframe/camera/framing.hpp"

namespace keyframe {

namespace {

// Room around the grown bounding sphere of `fixed`, so the object never touches the
// frame edge (and antialiasing at the edge never clips it).
constexpr double kFixedMargin = 1.15;
// No lens is wider: past it the object would be framed only in the middle of a
// smear, and POV-Ray refuses 180.
constexpr double kWidestAngleDegrees = 179;

const char* mode_name(CameraMode mode) {
  switch (mode) {
    case CameraMode::frame:
      return "frame";
    case CameraMode::chase:
      return "chase";
    case CameraMode::track:
      return "track";
    case CameraMode::fixed:
      return "fixed";
    case CameraMode::path:
      break;
  }
  return "path";
}

double nominal_vertical_fov() { return degrees_to_radians(kNominalVerticalFovDegrees); }

// The distance at which the nominal lens frames a sphere of radius 1 (frame and chase):
// that of radius r is r times it, bit for bit (distance_for_framing is r sqrt(...)).
double unit_framing_distance(const CameraSettings& settings) {
  return distance_for_framing(1, nominal_vertical_fov(),
                              height_fraction(settings.framing, settings.aspect()));
}

}  // namespace

PathBounds sample_path_bounds(const CameraTarget& target, const FrameTiming& timing) {
  PathBounds bounds;
  bounds.object_radius = target.largest_radius();
  TargetSampler sampler(target);
  bool first = true;
  for (std::uint64_t i = 0; i < timing.count; ++i) {
    const std::vector<Vec3>& positions = sampler.positions(timing.time(i));
    for (std::size_t m : target.framed()) {
      const Vec3 p = positions[m];
      bounds.min = first ? p : component_min(bounds.min, p);
      bounds.max = first ? p : component_max(bounds.max, p);
      first = false;
    }
  }
  bounds.center = (bounds.min + bounds.max) * 0.5;
  std::vector<Vec3> previous;
  for (std::uint64_t i = 0; i < timing.count; ++i) {
    const std::vector<Vec3>& positions = sampler.positions(timing.time(i));
    for (std::size_t m : target.framed()) {
      const Vec3 p = positions[m];
      bounds.radius = std::max(bounds.radius, length(p - bounds.center));
      if (i > 0) bounds.largest_step = std::max(bounds.largest_step, length(p - previous[m]));
    }
    previous = positions;
  }
  return bounds;
}

PathBounds sample_path_bounds(const Interpolator& interpolator, const FrameTiming& timing,
                              double object_radius) {
  return sample_path_bounds(CameraTarget::single(interpolator, object_radius), timing);
}

Vec3 fixed_camera_location(const PathBounds& path, const CameraSettings& settings) {
  const double half_vertical = nominal_vertical_fov() / 2;
  const double half_horizontal = horizontal_fov(nominal_vertical_fov(), settings.aspect()) / 2;
  // The cone inscribed in the image frustum has the smaller half angle: a tall image
  // is limited by its width.
  const double half_cone = std::min(half_vertical, half_horizontal);
  // Every radius is > 0 (checked with the options and the target), so a one-point path
  // still gets a camera at a positive distance.
  const double reach = path.radius + path.object_radius;
  return path.center +
         normalized(settings.direction) * (kFixedMargin * reach / std::sin(half_cone));
}

namespace {

// A group's lens (docs/camera.md, "Several objects"): the tangent of half the vertical
// field of view at which every framed member's sphere, seen from `location` looking at
// `look_at` with `sky` up, lies within --framing of the image about its centre, the
// larger of height and width deciding as for one object. Each sphere's extent across
// the image is exact: the plane through the camera and the image's up (or right) axis
// tangent to a sphere at (x, z) in view coordinates, radius r, meets the image at
// (x z +- r sqrt(x^2 + z^2 - r^2)) / (z^2 - r^2). Nothing when the camera is not wholly
// behind a member's sphere (z <= r), where the extent is unbounded.
std::optional<double> group_tangent(const CameraTarget& target, const std::vector<Vec3>& positions,
                                    Vec3 location, Vec3 look_at, Vec3 sky,
                                    const CameraSettings& settings) {
  const Vec3 forward = normalized(look_at - location);
  const Vec3 right = normalized(cross(sky, forward));
  const Vec3 up = cross(forward, right);
  double across = 0, high = 0;
  for (std::size_t m : target.framed()) {
    const double r = target.members()[m].radius;
    const Vec3 d = positions[m] - location;
    const double z = dot(d, forward);
    if (!(z > r)) return std::nullopt;
    const double zz = (z - r) * (z + r);
    const double x = std::fabs(dot(d, right)), y = std::fabs(dot(d, up));
    across = std::max(across, (x * z + r * std::sqrt(x * x + zz)) / zz);
    high = std::max(high, (y * z + r * std::sqrt(y * y + zz)) / zz);
  }
  return std::max(high, across / settings.aspect()) / settings.framing;
}

// The same tangent for the group's sphere of `radius` about the aim at `distance`: the
// lens of one object of that radius.
double sphere_tangent(double radius, double distance, const CameraSettings& settings) {
  return std::tan(vertical_fov_for_framing(radius, distance,
                                           height_fraction(settings.framing, settings.aspect())) /
                  2);
}

}  // namespace

std::optional<double> framing_angle_degrees(Vec3 location, Vec3 aim, double radius,
                                            const CameraSettings& settings) {
  const double distance = length(aim - location);
  if (!(distance > radius)) return std::nullopt;
  const double vertical = vertical_fov_for_framing(
      radius, distance, height_fraction(settings.framing, settings.aspect()));
  const double degrees = horizontal_fov(vertical, settings.aspect()) * (180 / kPi);
  if (!(degrees < kWidestAngleDegrees)) return std::nullopt;
  return degrees;
}

CameraPlanner::CameraPlanner(const CameraTarget& target, const FrameTiming& timing,
                             const CameraSettings& settings, const PathBounds& path,
                             const CameraPath* keyed, const MotionBlur& blur)
    : target_(&target),
      settings_(settings),
      path_(path),
      keyed_(keyed),
      unit_distance_(unit_framing_distance(settings)) {
  fixed_location_ = fixed_camera_location(path, settings);
  // A single frame shows no motion: nothing to smooth, no direction of travel (and a
  // clip shorter than a frame may be as short as 1e-310 s, found by make fuzz).
  const bool moves = timing.count > 1;
  // A group's reach, planned over the clip (camera_target.hpp); one object's is its
  // radius, and `fixed` frames the path, not the group.
  if (target.is_group() && moves && settings.smooth_seconds > 0 &&
      settings.mode != CameraMode::fixed) {
    envelope_.emplace(target, settings.smooth_seconds, timing.fps);
  }
  plan_mode(timing, moves);
  if (follow_ && moves) hold_follow_views(timing);
  if (envelope_) plan_lens();
  // One pass over the views for the box of camera locations (the frames' alone, so
  // that a blur leaves the frames' scenes as they were), and to check that the camera
  // keeps out of the object: a keyed camera may come into it, and a planned one must
  // not (its view would be an internal error), so a run is refused before it writes.
  // Every view is taken at a frame's time or, with a blur, at a sub-frame's (k >= 0):
  // the frames, then the sub-frames, each in increasing time as the sampler expects
  // (the shutters of two frames never overlap).
  TargetSampler sampler(target);
  for (std::uint64_t i = 0; i < timing.count; ++i) {
    const double t = timing.time(i);
    check_view(t, i, -1, sampler.positions(t));
  }
  for (std::uint64_t i = 0; blur.enabled() && i < timing.count; ++i) {
    for (int k = 0; k < blur.subframes; ++k) {
      const double t = subframe_time(timing, i, blur, k);
      check_view(t, i, k, sampler.positions(t));
    }
  }
}

void CameraPlanner::plan_mode(const FrameTiming& timing, bool moves) {
  // The least distance over the clip: the follow plan's bounds hold at it, and so at
  // every larger one.
  const double least_distance =
      (envelope_ ? envelope_->smallest() : target_->largest_radius()) * unit_distance_;
  switch (settings_.mode) {
    case CameraMode::frame:
      // A smoothing shorter than a frame is not seen in the frames; at least one frame
      // (as the chase camera's), so that the smoothed path's grid costs what the frames
      // need: a few frames far apart in time never pay for a grid of sigma / 8 over the
      // whole clip (seconds of planning once, found by make fuzz).
      follow_.emplace(aim_path(*target_), least_distance, normalized(settings_.direction),
                      moves && settings_.smooth_seconds > 0
                          ? std::max(settings_.smooth_seconds, 1 / timing.fps)
                          : 0);
      break;
    case CameraMode::chase:
      chase_.emplace(aim_path(*target_), least_distance, settings_.smooth_seconds, 1 / timing.fps,
                     moves);
      break;
    default:
      break;
  }
}

void CameraPlanner::plan_lens() {
  // The share of the group's sphere's lens that the members' own extent needs, at each
  // of the reach envelope's grid points, planned as the reach is: smooth, no lag, and
  // lifted where it falls short, so the zoom does not jump when another member becomes
  // the farthest. Each view takes at least the exact share (group_angle_degrees).
  TargetSampler sampler(*target_);
  SkyKeeper sky;
  std::vector<double> share(envelope_->size(), 1.0);
  for (std::size_t j = 0; j < share.size(); ++j) {
    const double t = envelope_->time(j);
    const std::vector<Vec3>& positions = sampler.positions(t);
    const Aimed a = aimed(t, positions);
    const Vec3 at = location(t, a);
    const std::optional<double> exact =
        group_tangent(*target_, positions, at, a.aim, sky.next(t, at, a.aim), settings_);
    if (exact)
      share[j] = std::min(1.0, *exact / sphere_tangent(a.radius, length(a.aim - at), settings_));
  }
  lens_.emplace(envelope_->time(0), envelope_->grid_step(), envelope_->sigma(), share);
}

double CameraPlanner::group_angle_degrees(double t, const Aimed& a, Vec3 location, Vec3 sky,
                                          const std::vector<Vec3>& positions) const {
  const double sphere = sphere_tangent(a.radius, length(a.aim - location), settings_);
  double tangent = sphere;
  if (const std::optional<double> exact =
          group_tangent(*target_, positions, location, a.aim, sky, settings_)) {
    tangent = std::min(sphere, std::max(*exact, lens_ ? lens_->at(t) * sphere : *exact));
  }
  return horizontal_fov(2 * std::atan(tangent), settings_.aspect()) * (180 / kPi);
}

void CameraPlanner::hold_follow_views(const FrameTiming& timing) {
  // The view bound (camera_follow.hpp) at every kFollowViewSamples-th of a frame from
  // the first frame to half a frame past the last: wherever a sub-frame may be, for
  // any --motion-blur and --shutter, and the same times without a blur, so that a
  // blurred run's frames keep the camera of a run without. (Before the first key and
  // after the last, object and smoothed path are both held: no offset there.) Each
  // time from integers, t_first + m / (samples fps).
  TargetSampler sampler(*target_);
  const std::uint64_t samples = kFollowViewSamples;
  const std::uint64_t last = (timing.count - 1) * samples + samples / 2;
  const double rate = static_cast<double>(samples) * timing.fps;
  double largest = 0;
  for (std::uint64_t m = 0; m <= last; ++m) {
    const double t = timing.start + static_cast<double>(m) / rate;
    largest = std::max(largest, follow_->smoothing_offset(t, target_->aim(sampler.positions(t))));
  }
  follow_->hold_views_within_reach(largest);
}

void CameraPlanner::check_view(double t, std::uint64_t i, int k,
                               const std::vector<Vec3>& positions) {
  const Aimed a = aimed(t, positions);
  const Vec3 at = location(t, a);
  if (k < 0) {
    location_min_ = i == 0 ? at : component_min(location_min_, at);
    location_max_ = i == 0 ? at : component_max(location_max_, at);
  }
  const double distance = length(a.aim - at);
  const std::optional<double> angle =
      settings_.mode == CameraMode::fixed
          ? std::optional<double>(horizontal_fov(nominal_vertical_fov(), settings_.aspect()) *
                                  (180 / kPi))
          : framing_angle_degrees(at, a.aim, a.radius, settings_);
  const bool clear = settings_.mode == CameraMode::fixed ? distance > a.radius : angle.has_value();
  if (clear) {
    if (k < 0 && target_->is_group()) {
      // The frames in order, so the sky is the one their views will have.
      const Vec3 look_at = settings_.mode == CameraMode::fixed ? path_.center : a.aim;
      const Vec3 sky = frames_sky_.next(t, at, look_at);
      note_small_members(t, at,
                         settings_.mode == CameraMode::fixed
                             ? *angle
                             : group_angle_degrees(t, a, at, sky, positions),
                         positions);
    }
    return;
  }
  const bool group = target_->is_group();
  const std::string what = group ? "group" : "object";
  const std::string where =
      "frame " + std::to_string(i) + (k < 0 ? "" : ", sub-frame " + std::to_string(k));
  const std::string how_close =
      " at t = " + format_number(t) + " s (" + where + "): " + format_number(distance) +
      (group ? " from the group's aim, " : " from its origin, ") +
      (distance <= a.radius ? "inside" : "too near to frame") +
      (group ? " the group's sphere of radius " + format_number(a.radius) +
                   " (that holds every framed object's bounding sphere)"
             : " its bounding sphere of radius " + format_number(a.radius) + " (--object-radius)");
  if (settings_.mode == CameraMode::path) {
    throw CameraError("the camera comes too close to the " + what + how_close +
                      (group ? "; move the camera keys farther from the objects' paths"
                             : "; move the camera keys farther from the object's path"));
  }
  // `track` and `fixed` stand clear of the path as the frames sample it, so only a
  // sub-frame between them comes here; `frame` and `chase` keep their distance by
  // construction (camera_follow.hpp, camera_chase.hpp), so for them this is a guard.
  const bool standing = settings_.mode == CameraMode::track || settings_.mode == CameraMode::fixed;
  throw CameraError(std::string("--camera ") + mode_name(settings_.mode) + ": the " + what +
                    " comes too close to the camera" + how_close +
                    (standing ? ": between two frames it passes where the camera stands; a higher "
                                "--fps, a shorter --shutter or another --camera keeps it out"
                              : ": it moves too fast for the camera to keep its distance; a "
                                "shorter --shutter, --camera-smooth 0 or another --camera keeps "
                                "it out"));
}

void CameraPlanner::note_small_members(double t, Vec3 location, double angle_degrees,
                                       const std::vector<Vec3>& positions) {
  const double vertical = vertical_fov(degrees_to_radians(angle_degrees), settings_.aspect());
  for (std::size_t m : target_->framed()) {
    const TargetMember& member = target_->members()[m];
    const double fraction =
        sphere_height_fraction(member.radius, length(positions[m] - location), vertical);
    if (!(fraction < kSmallMemberFraction)) continue;
    auto it = std::find_if(small_members_.begin(), small_members_.end(),
                           [&](const SmallMember& s) { return s.name == member.name; });
    if (it == small_members_.end()) {
      small_members_.push_back({member.name, t, t, fraction});
    } else {
      it->last_time = t;
      it->smallest_fraction = std::min(it->smallest_fraction, fraction);
    }
  }
}

CameraPlanner::Aimed CameraPlanner::aimed(double t, const std::vector<Vec3>& positions) const {
  Aimed a;
  a.aim = target_->aim(positions);
  a.reach = target_->reach(positions, a.aim);
  const double planned = envelope_ ? envelope_->at(t) : a.reach;
  a.radius = std::max(planned, a.reach);
  a.distance = planned * unit_distance_;
  return a;
}

Vec3 CameraPlanner::location(double t, const Aimed& a) const {
  switch (settings_.mode) {
    case CameraMode::frame:
      return follow_->location(t, a.aim, a.distance);
    case CameraMode::chase:
      return chase_->location(t, a.aim, a.distance);
    case CameraMode::path:
      return keyed_->position(t);
    case CameraMode::track:
    case CameraMode::fixed:
      break;
  }
  return fixed_location_;
}

CameraView CameraPlanner::view(double t, const std::vector<Vec3>& positions) {
  const Aimed a = aimed(t, positions);
  CameraView view;
  view.location = location(t, a);
  if (settings_.mode == CameraMode::fixed) {
    view.look_at = path_.center;
    view.angle_degrees = horizontal_fov(nominal_vertical_fov(), settings_.aspect()) * (180 / kPi);
  } else if (target_->is_group()) {
    view.look_at = a.aim;
    view.sky = sky_.next(t, view.location, view.look_at);
    view.angle_degrees = group_angle_degrees(t, a, view.location, view.sky, positions);
    return view;
  } else {
    view.look_at = a.aim;
    // The planner has checked every view, frames and sub-frames, in every mode.
    const std::optional<double> angle =
        framing_angle_degrees(view.location, a.aim, a.radius, settings_);
    if (!angle) throw std::logic_error("internal error: the camera came inside the object");
    view.angle_degrees = *angle;
  }
  view.sky = sky_.next(t, view.location, view.look_at);
  return view;
}

}  // namespace keyframe
