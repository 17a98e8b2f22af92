// What a glTF asset of the animation holds, in glTF's axes and before any file
// format (gltf_writer.hpp writes it): every object's and the camera's channels, which
// of them are the curves themselves and which are samples of them, and the camera's
// lens. Each object's channels are made from its own curves and its own pose in every
// frame, by the rules below, as for one object alone.
//
// Axes. POV-Ray is left-handed with y up, glTF right-handed with y up, its camera
// looking down its own -z. The mirror M = diag(1, 1, -1) takes one to the other: a
// point p becomes M p, a rotation R becomes M R M, which for the unit quaternion
// (w, x, y, z) is (w, -x, -y, z) (a reflection turns the axis, a pseudovector, into
// -M a, and keeps the angle). One POV-Ray unit is one metre.
//
// Time. A channel's times are seconds after the first frame: frame i is at i / fps,
// from the index, as in the scenes. glTF holds each channel at its first value before
// its first key and at its last value after its last key.
//
// Channels.
// - Exact, the curve itself, when glTF's own interpolation is keyframe's: with u linear
//   in t in every segment (--ease linear, --speed keys),
//   - translation: linear is glTF's LINEAR through the keys; every Catmull-Rom kind
//     (uniform, centripetal, chordal, either --tangents) is a cubic in u, and so in t,
//     on each segment, which glTF's CUBICSPLINE holds exactly with its tangents per
//     second: the out-tangent of key k is dp/du(k, 0) / h_k and the in-tangent
//     dp/du(k-1, 1) / h_{k-1}, h the segments' durations;
//   - rotation: slerp on the shortest arc (without --spins) is glTF's LINEAR, the
//     keys' quaternions in one hemisphere one after the other; two keys a half turn
//     apart get the curve's midpoint between them (otherwise glTF's slerp could turn
//     either way).
// - Baked, everything else (Bezier and squad rotation, --spins, any --ease or ease
//   scope, --speed constant, and the camera always), and every channel with
//   --gltf-bake: one LINEAR key per frame. The
//   asset then equals the scenes at the frames, and between them is glTF's LINEAR
//   (slerp for rotations).
// - The camera's field of view: constant unless the camera zooms, then one key a
//   frame through KHR_animation_pointer (/cameras/0/perspective/yfov).
// An exact channel whose key times are too close together for 32-bit floats (glTF's)
// to tell them apart is baked instead; frames that close are an error (the
// constructor's).
#pragma once

#include <cstdint>
#include <deque>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "keyframe/camera/camera.hpp"
#include "keyframe/camera/frame_state.hpp"
#include "keyframe/load/planned_animation.hpp"
#include "keyframe/motion/interpolate.hpp"
#include "keyframe/motion/sampler.hpp"

namespace keyframe {

// POV-Ray's axes to glTF's.
constexpr Vec3 to_gltf(Vec3 p) { return {p.x, p.y, -p.z}; }
constexpr Quat to_gltf(Quat q) { return {q.w, -q.x, -q.y, q.z}; }

// The rotation of a glTF camera node (local +x right, +y up, looking down -z) that
// sees what POV-Ray's look_at camera of `view` sees: POV-Ray's right = sky x d and
// up = d x right (d the view direction), mirrored into glTF's axes. In glTF's axes.
Quat gltf_camera_rotation(const CameraView& view);

enum class GltfInterpolation { linear, cubic_spline };

struct GltfChannel {
  GltfInterpolation interpolation = GltfInterpolation::linear;
  bool exact = false;        // the curve itself (true) or one key a frame (false)
  int width = 3;             // floats a value: 3 (translation), 4 (rotation), 1 (yfov)
  std::vector<float> times;  // s after the first frame
  // `width` floats a key, rotations as glTF orders them (x, y, z, w); for
  // cubic_spline, each key's in-tangent, value and out-tangent.
  std::vector<float> values;

  std::size_t key_count() const { return times.size(); }
};

// One object's node and what moves it.
struct GltfObjectChannels {
  std::string name;  // the node's: the object's NAME ("object" for a key file alone)
  GltfChannel translation, rotation;
};

struct GltfAnimation {
  std::vector<GltfObjectChannels> objects;  // in the plan's order
  GltfChannel camera_translation, camera_rotation;
  std::optional<GltfChannel> camera_yfov;  // present when the camera zooms
  double yfov = 0;                         // the first frame's, radians
  double aspect = 1;                       // width / height
  double znear = 0, zfar = 0;              // m: about every object at every frame

  // "object translation exact (CUBICSPLINE, 5 keys), rotation ...; camera ..." for the
  // run's summary, each object under its name.
  std::string describe() const;
};

// A --gltf that cannot be written: the frames' times cannot all be told apart in
// 32-bit floats.
struct GltfError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

// Collects the channels while the run makes its frames: the exact ones from the
// curves at once, the baked ones one frame at a time.
class GltfRecorder {
 public:
  // `bake`: every channel one key a frame (--gltf-bake), for importers that do not
  // interpolate as glTF says (Blender 3.4: LINEAR rotations by nlerp, CUBICSPLINE
  // without its tangents). Throws GltfError when two frames' times would be one
  // 32-bit float. `objects`: the plan's, each with its interpolator; each frame's
  // poses are theirs, in their order.
  GltfRecorder(const std::deque<PlannedObject>& objects, const FrameTiming& timing, double aspect,
               bool bake = false);

  // Frames in order, every one of them.
  void add_frame(const FrameState& frame);

  GltfAnimation finish();

 private:
  GltfAnimation animation_;
  std::vector<double> radii_;  // each object's
  std::vector<float> frame_times_;
  std::vector<float> yfovs_;
  // From the camera to the nearest and farthest reach of any object's sphere, over
  // the frames.
  double nearest_ = 0, farthest_ = 0;
  std::vector<Quat> last_objects_;  // each object's previous baked key, for its hemisphere
  Quat last_camera_;
};

}  // namespace keyframe
