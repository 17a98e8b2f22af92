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

// The distance at which the nominal lens frames the object (frame and chase).
double framing_distance(const CameraSettings& settings) {
  return distance_for_framing(settings.object_radius, nominal_vertical_fov(),
                              height_fraction(settings.framing, settings.aspect()));
}

}  // namespace

PathBounds sample_path_bounds(const Interpolator& interpolator, const FrameTiming& timing) {
  PathBounds bounds;
  Sampler sampler(interpolator);
  for (std::uint64_t i = 0; i < timing.count; ++i) {
    const Vec3 p = sampler.position(timing.time(i));
    bounds.min = i == 0 ? p : component_min(bounds.min, p);
    bounds.max = i == 0 ? p : component_max(bounds.max, p);
  }
  bounds.center = (bounds.min + bounds.max) * 0.5;
  Vec3 previous;
  for (std::uint64_t i = 0; i < timing.count; ++i) {
    const Vec3 p = sampler.position(timing.time(i));
    bounds.radius = std::max(bounds.radius, length(p - bounds.center));
    if (i > 0) bounds.largest_step = std::max(bounds.largest_step, length(p - previous));
    previous = p;
  }
  return bounds;
}

Vec3 fixed_camera_location(const PathBounds& path, const CameraSettings& settings) {
  const double half_vertical = nominal_vertical_fov() / 2;
  const double half_horizontal = horizontal_fov(nominal_vertical_fov(), settings.aspect()) / 2;
  // The cone inscribed in the image frustum has the smaller half angle: a tall image
  // is limited by its width.
  const double half_cone = std::min(half_vertical, half_horizontal);
  // object_radius > 0 (checked with the options), so a one-point path still gets a
  // camera at a positive distance.
  const double reach = path.radius + settings.object_radius;
  return path.center +
         normalized(settings.direction) * (kFixedMargin * reach / std::sin(half_cone));
}

std::optional<double> framing_angle_degrees(Vec3 location, Vec3 object,
                                            const CameraSettings& settings) {
  const double distance = length(object - location);
  if (!(distance > settings.object_radius)) return std::nullopt;
  const double vertical = vertical_fov_for_framing(
      settings.object_radius, distance, height_fraction(settings.framing, settings.aspect()));
  const double degrees = horizontal_fov(vertical, settings.aspect()) * (180 / kPi);
  if (!(degrees < kWidestAngleDegrees)) return std::nullopt;
  return degrees;
}

CameraPlanner::CameraPlanner(const Interpolator& interpolator, const FrameTiming& timing,
                             const CameraSettings& settings, const PathBounds& path,
                             const CameraPath* keyed, const MotionBlur& blur)
    : settings_(settings), path_(path), keyed_(keyed) {
  fixed_location_ = fixed_camera_location(path, settings);
  // A single frame shows no motion: nothing to smooth, no direction of travel (and a
  // clip shorter than a frame may be as short as 1e-310 s, found by make fuzz).
  const bool moves = timing.count > 1;
  switch (settings.mode) {
    case CameraMode::frame:
      // A smoothing shorter than a frame is not seen in the frames; at least one frame
      // (as the chase camera's), so that the smoothed path's grid costs what the frames
      // need: a few frames far apart in time never pay for a grid of sigma / 8 over the
      // whole clip (seconds of planning once, found by make fuzz).
      follow_.emplace(interpolator, framing_distance(settings), normalized(settings.direction),
                      moves && settings.smooth_seconds > 0
                          ? std::max(settings.smooth_seconds, 1 / timing.fps)
                          : 0);
      break;
    case CameraMode::chase:
      chase_.emplace(interpolator, framing_distance(settings), settings.smooth_seconds,
                     1 / timing.fps, moves);
      break;
    default:
      break;
  }
  // Every view is taken at a frame's time or, with a blur, at a sub-frame's (k >= 0):
  // the frames, then the sub-frames, each in increasing time as the sampler expects
  // (the shutters of two frames never overlap).
  const auto each_view = [&](auto&& visit) {
    for (std::uint64_t i = 0; i < timing.count; ++i) visit(timing.time(i), i, -1);
    for (std::uint64_t i = 0; blur.enabled() && i < timing.count; ++i) {
      for (int k = 0; k < blur.subframes; ++k) visit(subframe_time(timing, i, blur, k), i, k);
    }
  };
  Sampler sampler(interpolator);
  if (follow_ && moves) {
    // The view bound (camera_follow.hpp) at every kFollowViewSamples-th of a frame from
    // the first frame to half a frame past the last: wherever a sub-frame may be, for
    // any --motion-blur and --shutter, and the same times without a blur, so that a
    // blurred run's frames keep the camera of a run without. (Before the first key and
    // after the last, object and smoothed path are both held: no offset there.) Each
    // time from integers, t_first + m / (samples fps).
    const std::uint64_t samples = kFollowViewSamples;
    const std::uint64_t last = (timing.count - 1) * samples + samples / 2;
    const double rate = static_cast<double>(samples) * timing.fps;
    double largest = 0;
    for (std::uint64_t m = 0; m <= last; ++m) {
      const double t = timing.start + static_cast<double>(m) / rate;
      largest = std::max(largest, follow_->smoothing_offset(t, sampler.position(t)));
    }
    follow_->hold_views_within_reach(largest);
  }
  // One pass over the views for the box of camera locations (the frames' alone, so
  // that a blur leaves the frames' scenes as they were), and to check that the camera
  // keeps out of the object: a keyed camera may come into it, and a planned one must
  // not (its view would be an internal error), so a run is refused before it writes.
  each_view([&](double t, std::uint64_t i, int k) {
    const Vec3 object = sampler.position(t);
    const Vec3 at = location(t, object);
    if (k < 0) {
      location_min_ = i == 0 ? at : component_min(location_min_, at);
      location_max_ = i == 0 ? at : component_max(location_max_, at);
    }
    const double distance = length(object - at);
    const bool clear = settings.mode == CameraMode::fixed
                           ? distance > settings.object_radius
                           : framing_angle_degrees(at, object, settings).has_value();
    if (clear) return;
    const std::string where =
        "frame " + std::to_string(i) + (k < 0 ? "" : ", sub-frame " + std::to_string(k));
    const std::string how_close =
        " at t = " + format_number(t) + " s (" + where + "): " + format_number(distance) +
        " from its origin, " +
        (distance <= settings.object_radius ? "inside" : "too near to frame") +
        " its bounding sphere of radius " + format_number(settings.object_radius) +
        " (--object-radius)";
    if (settings.mode == CameraMode::path) {
      throw CameraError("the camera comes too close to the object" + how_close +
                        "; move the camera keys farther from the object's path");
    }
    // `track` and `fixed` stand clear of the path as the frames sample it, so only a
    // sub-frame between them comes here; `frame` and `chase` keep their distance by
    // construction (camera_follow.hpp, camera_chase.hpp), so for them this is a guard.
    const bool standing = settings.mode == CameraMode::track || settings.mode == CameraMode::fixed;
    throw CameraError(std::string("--camera ") + mode_name(settings.mode) +
                      ": the object comes too close to the camera" + how_close +
                      (standing
                           ? ": between two frames it passes where the camera stands; a higher "
                             "--fps, a shorter --shutter or another --camera keeps it out"
                           : ": it moves too fast for the camera to keep its distance; a "
                             "shorter --shutter, --camera-smooth 0 or another --camera keeps "
                             "it out"));
  });
}

Vec3 CameraPlanner::location(double t, Vec3 object_position) const {
  switch (settings_.mode) {
    case CameraMode::frame:
      return follow_->location(t, object_position);
    case CameraMode::chase:
      return chase_->location(t, object_position);
    case CameraMode::path:
      return keyed_->position(t);
    case CameraMode::track:
    case CameraMode::fixed:
      break;
  }
  return fixed_location_;
}

CameraView CameraPlanner::view(double t, Vec3 object_position) {
  CameraView view;
  view.location = location(t, object_position);
  if (settings_.mode == CameraMode::fixed) {
    view.look_at = path_.center;
    view.angle_degrees = horizontal_fov(nominal_vertical_fov(), settings_.aspect()) * (180 / kPi);
  } else {
    view.look_at = object_position;
    // The planner has checked every view, frames and sub-frames, in every mode.
    const std::optional<double> angle =
        framing_angle_degrees(view.location, object_position, settings_);
    if (!angle) throw std::logic_error("internal error: the camera came inside the object");
    view.angle_degrees = *angle;
  }
  view.sky = sky_.next(t, view.location, view.look_at);
  return view;
}

}  // namespace keyframe
