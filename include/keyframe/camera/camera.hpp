// The camera stage: where the camera stands in every frame, what it looks at, and the
// lens that keeps the object at its size on screen. docs/camera.md has each mode's
// definition and guarantees.
//
// The camera films a target (camera_target.hpp): one object, or a group. What follows
// speaks of one object; for a group, the object's origin is the group's aim, its sphere
// the group's (of the reach about the aim, planned over the clip: docs/camera.md,
// "Several objects"), and the frame and chase distances grow and shrink with it.
//
// In every mode but `fixed` the camera looks at the object's origin, so the object
// is at the centre of every frame, and `angle` is chosen from the actual distance so
// that the object's bounding sphere (--object-radius) fills --framing of the image
// height (framing.hpp: the exact size, not the small-angle one).
// - frame: travels with the object, seen from --camera-direction at the distance the
//   nominal 40-degree lens needs; its own path is the object's smoothed over the clip
//   (camera_follow.hpp), so it does not shake at corners.
// - chase: behind and above the object's direction of travel, world up, no roll;
//   the heading is smoothed over the clip and turns at a bounded rate
//   (camera_chase.hpp).
// - track: stands at one place for the whole clip (the fixed location below) and
//   turns and zooms to keep the object framed.
// - fixed: the same place, looking at the path's centre with the nominal lens: the
//   whole path in view, a locked-off shot. The path's bounding sphere, grown by the
//   object's radius, lies inside the cone inscribed in the image, with a margin.
// - path: a camera path keyed by the user (camera_path.hpp), looking at the object.
// The sky never flips between frames (camera_sky.hpp).
#pragma once

#include <cstdint>
#include <memory>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "keyframe/base/math.hpp"
#include "keyframe/camera/camera_chase.hpp"
#include "keyframe/camera/camera_follow.hpp"
#include "keyframe/camera/camera_path.hpp"
#include "keyframe/camera/camera_sky.hpp"
#include "keyframe/camera/camera_target.hpp"
#include "keyframe/motion/interpolate.hpp"
#include "keyframe/motion/motion_blur.hpp"
#include "keyframe/motion/sampler.hpp"

namespace keyframe {

enum class CameraMode { frame, chase, track, fixed, path };

struct CameraSettings {
  CameraMode mode = CameraMode::frame;
  int width = 640;   // pixels: only the aspect ratio matters here
  int height = 480;  // pixels
  // --object-radius: the bounding radius of the template's object, and of a member that
  // gives none; the planner frames its target's radii.
  double object_radius = 1.0;
  double framing = 0.4;  // share of the image height the object's sphere fills
  // Where the camera is seen from the object (frame), or from the path's centre
  // (track, fixed): in front (-z), a little to the right and above, so that motion in
  // x, y and z all show. Any length but zero.
  Vec3 direction{0.45, 0.3, -1.0};
  double smooth_seconds = 0.5;  // frame, chase: the smoothing's standard deviation, s

  double aspect() const { return static_cast<double>(width) / height; }
};

// The framed members' paths as sampled at the frame times.
struct PathBounds {
  Vec3 min, max;             // their bounding box
  Vec3 center;               // the box's centre
  double radius = 0;         // the farthest sampled position from the centre
  double largest_step = 0;   // the farthest a member moves from one frame to the next
  double object_radius = 0;  // the largest framed member's radius
};

// Two passes over the framed members' positions at the frame times: the box for the
// centre, then the radius (tighter than the box's half diagonal) and the largest step.
PathBounds sample_path_bounds(const CameraTarget& target, const FrameTiming& timing);
// One object of `object_radius`.
PathBounds sample_path_bounds(const Interpolator& interpolator, const FrameTiming& timing,
                              double object_radius = 1);

// What one frame's camera block says.
struct CameraView {
  Vec3 location;
  Vec3 look_at;
  Vec3 sky;
  double angle_degrees = 0;  // POV-Ray's `angle`: the horizontal field of view
};

// `track` and `fixed` stand here: the path's centre plus the unit direction times
// D = 1.15 (R_path + r) / sin(c), c the half angle of the cone inscribed in the
// nominal lens's image, r the largest framed radius (path.object_radius). Seen from
// there with that lens, every framed object is wholly in view anywhere on its path.
Vec3 fixed_camera_location(const PathBounds& path, const CameraSettings& settings);

// The lens for a camera at `location` looking at the sphere of `radius` about `aim`
// (the object's, or the group's): the horizontal angle (degrees) at which the sphere
// fills the framing. Nothing when the camera is inside the sphere, or so near it that
// no lens of less than 179 degrees frames it.
std::optional<double> framing_angle_degrees(Vec3 location, Vec3 aim, double radius,
                                            const CameraSettings& settings);

// Below this share of the image height a framed member of a group is too small to read
// (sphere_height_fraction: its own sphere at its own distance, through the view's lens).
constexpr double kSmallMemberFraction = 0.02;

// A framed member of a group under kSmallMemberFraction in some frames: the first and
// last such frame's time, and the smallest share it had.
struct SmallMember {
  std::string name;
  double first_time = 0, last_time = 0;  // s
  double smallest_fraction = 1;
};

// A camera too close to the object (a keyed path): the run stops with this message.
struct CameraError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

// Plans the camera over the whole clip once, then gives each frame's view. Views are
// asked for in increasing time: the sky carries over from one frame to the next.
class CameraPlanner {
 public:
  // `target` outlives the planner (and its copies). `path` is
  // sample_path_bounds(target, timing).
  // `keyed` is the camera path of CameraMode::path (and must then be given). Every
  // view, at each frame and at each sub-frame of `blur` (whose scenes are views too),
  // is checked before any is given: throws CameraError when a keyed camera comes so
  // close to the object that no lens frames it (or into it), and when a planned one
  // would (an object too fast for `track` between two frames, say: `frame` holds its
  // camera back instead, camera_follow.hpp). `fixed`, whose lens is the nominal one,
  // needs only to stay out of the object's sphere.
  CameraPlanner(const CameraTarget& target, const FrameTiming& timing,
                const CameraSettings& settings, const PathBounds& path, const CameraPath* keyed,
                const MotionBlur& blur = {});

  // `positions`: the members' at t, in the target's order (TargetSampler::positions).
  CameraView view(double t, const std::vector<Vec3>& positions);

  // A group's framed members too small to read in some frame (not sub-frames), in the
  // order each first was; none for one framed object (its size is the framing's, or in
  // `fixed` the path's, as it always was).
  const std::vector<SmallMember>& small_members() const { return small_members_; }

  // The sky's state between two views. A consumer that asks for views out of order
  // (the viewer scrubbing back) keeps the state after each frame's view and restores
  // it, so that a view at a time between frames i and i + 1 is the one the planner
  // gives after frame i, as a sub-frame's is.
  const SkyKeeper& sky_state() const { return sky_; }
  void restore_sky_state(const SkyKeeper& state) { sky_ = state; }

  // The box of the camera's locations over all frames (KF_Camera_Min, KF_Camera_Max).
  Vec3 location_min() const { return location_min_; }
  Vec3 location_max() const { return location_max_; }

 private:
  // What a view at t frames: the aim, the reach R, the radius framed, max(R_s, R), and
  // the distance of `frame` and `chase`, R_s times that for a unit sphere.
  struct Aimed {
    Vec3 aim;
    double reach = 0, radius = 0, distance = 0;
  };
  Aimed aimed(double t, const std::vector<Vec3>& positions) const;
  Vec3 location(double t, const Aimed& aimed) const;
  void plan_mode(const FrameTiming& timing, bool moves);
  void hold_follow_views(const FrameTiming& timing);
  void plan_lens();
  // A group's lens at a view: its members' own extent (docs/camera.md), no less than
  // the planned share of the sphere's lens, no more than that lens.
  double group_angle_degrees(double t, const Aimed& a, Vec3 location, Vec3 sky,
                             const std::vector<Vec3>& positions) const;
  void check_view(double t, std::uint64_t frame, int subframe, const std::vector<Vec3>& positions);
  void note_small_members(double t, Vec3 location, double angle_degrees,
                          const std::vector<Vec3>& positions);

  const CameraTarget* target_;
  CameraSettings settings_;
  PathBounds path_;
  const CameraPath* keyed_;
  Vec3 fixed_location_;
  std::optional<FollowPlan> follow_;
  std::optional<ChasePlan> chase_;
  std::optional<ReachEnvelope> envelope_;  // a moving group's, smoothed
  std::optional<ClipEnvelope> lens_;       // the share of its sphere's lens it needs
  SkyKeeper frames_sky_;                   // while planning: the frames' skies, in order
  double unit_distance_ = 0;               // `frame`'s distance for a sphere of radius 1
  SkyKeeper sky_;
  Vec3 location_min_, location_max_;
  std::vector<SmallMember> small_members_;
};

}  // namespace keyframe
