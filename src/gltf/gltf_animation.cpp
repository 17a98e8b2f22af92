// glTF export, first half: the channels, in glTF's axes (gltf_animation.hpp).
#include "keyframe/gltf/gltf_animation.hpp"

#include <algorithm>
#include <cmath>

#include "keyframe/base/number_format.hpp"
#include "keyframe/camera/framing.hpp"

namespace keyframe {

namespace {

// The camera "zooms" when its field of view leaves the first frame's by more than
// this share of it; below it a constant yfov is within glTF's float precision
// (1.2e-7) of every frame's anyway.
constexpr double kZoomTolerance = 1e-6;
// |q . q'| below this is a half turn for glTF's slerp: within 0.11 degrees of it, far
// beyond what rounding to floats (1e-7) could tip to the other side.
constexpr double kHalfTurnDot = 1e-3;

// glTF's floats. A value that is not finite is a bug upstream (as for a scene).
float to_float(double v) {
  if (!std::isfinite(v)) throw std::logic_error("a non-finite number reached the glTF export");
  return static_cast<float>(v);
}

void append(std::vector<float>& out, Vec3 v) {
  out.insert(out.end(), {to_float(v.x), to_float(v.y), to_float(v.z)});
}

// glTF orders a quaternion x, y, z, w.
void append(std::vector<float>& out, Quat q) {
  out.insert(out.end(), {to_float(q.x), to_float(q.y), to_float(q.z), to_float(q.w)});
}

// q or -q, whichever is nearer `previous`: the same rotation, and glTF's LINEAR then
// turns the short way from one key to the next in any viewer, including those that
// do not pick the shorter arc themselves.
Quat same_hemisphere(Quat q, Quat previous) { return dot(q, previous) < 0 ? -q : q; }

const char* interpolation_name(const GltfChannel& channel) {
  return channel.interpolation == GltfInterpolation::cubic_spline ? "CUBICSPLINE" : "LINEAR";
}

std::string describe_channel(const char* name, const GltfChannel& channel) {
  std::string out = name;
  if (channel.exact) {
    out += " exact (";
    out += interpolation_name(channel);
    out += ", " + std::to_string(channel.key_count()) +
           (channel.key_count() == 1 ? " key)" : " keys)");
  } else {
    out += " baked (" + std::to_string(channel.key_count()) +
           (channel.key_count() == 1 ? " frame)" : " frames)");
  }
  return out;
}

}  // namespace

Quat gltf_camera_rotation(const CameraView& view) {
  const Vec3 d = normalized(view.look_at - view.location);
  const Vec3 right = normalized(cross(view.sky, d));
  const Vec3 up = cross(d, right);
  // glTF's camera: +x right, +y up, -z ahead. M keeps the determinant of (right, up,
  // d) = 1 for (M right, M up, -M d): a rotation.
  const Vec3 x = to_gltf(right), y = to_gltf(up), z = to_gltf(d) * -1.0;
  Mat3 r;
  r.m = {{{x.x, y.x, z.x}, {x.y, y.y, z.y}, {x.z, y.z, z.z}}};
  return quat_from_rotation(r);
}

std::string GltfAnimation::describe() const {
  std::string out;
  for (const GltfObjectChannels& object : objects) {
    out += describe_channel((object.name + " translation").c_str(), object.translation) + ", " +
           describe_channel("rotation", object.rotation) + "; ";
  }
  return out + describe_channel("camera", camera_translation) +
         (camera_yfov ? ", yfov baked (KHR_animation_pointer)"
                      : ", yfov constant (" +
                            format_number(std::round(yfov * 180 / kPi * 1e4) / 1e4) + " degrees)");
}

namespace {

// Every frame's time, as glTF's floats. Throws GltfError when two are one float.
std::vector<float> frame_times(const FrameTiming& timing) {
  const auto frame_time = [&](std::uint64_t i) {
    return to_float(static_cast<double>(i) / timing.fps);
  };
  const auto same_time = [&](std::uint64_t i) {
    return GltfError("--gltf: frames " + std::to_string(i - 1) + " and " + std::to_string(i) +
                     " (" + format_number(static_cast<double>(i) / timing.fps) +
                     " s after the first) have the same time in glTF's 32-bit floats; "
                     "use a lower --fps or a shorter animation");
  };
  // Frames apart at the end, where a float's step is largest, are apart everywhere:
  // that check comes first, before the times are stored; every frame is checked too.
  if (timing.count > 1 && !(frame_time(timing.count - 1) > frame_time(timing.count - 2))) {
    throw same_time(timing.count - 1);
  }
  std::vector<float> times;
  times.reserve(timing.count);
  for (std::uint64_t i = 0; i < timing.count; ++i) {
    const float t = frame_time(i);
    if (i > 0 && !(t > times.back())) throw same_time(i);
    times.push_back(t);
  }
  return times;
}

// The curve's own translation keys, LINEAR or CUBICSPLINE with its tangents.
void exact_translation(const Interpolator& interpolator, const std::vector<float>& key_times,
                       GltfChannel& translation) {
  const Track& track = interpolator.track();
  translation.exact = true;
  translation.times = key_times;
  // One key has no segment, and nothing to be smooth about.
  const bool cubic =
      interpolator.options().translation != TranslationMode::linear && track.size() > 1;
  translation.interpolation = cubic ? GltfInterpolation::cubic_spline : GltfInterpolation::linear;
  for (std::size_t k = 0; k < track.size(); ++k) {
    if (!cubic) {
      append(translation.values, to_gltf(track.position(k)));
      continue;
    }
    // dp/du over the segment's duration is dp/dt. The first key's in-tangent and
    // the last's out-tangent shape no segment; glTF wants them all the same.
    const Vec3 in =
        k > 0 ? interpolator.velocity(k - 1, 1) * (1.0 / (track.time(k) - track.time(k - 1)))
              : Vec3{};
    const Vec3 out = k + 1 < track.size()
                         ? interpolator.velocity(k, 0) * (1.0 / (track.time(k + 1) - track.time(k)))
                         : Vec3{};
    append(translation.values, to_gltf(in));
    append(translation.values, to_gltf(track.position(k)));
    append(translation.values, to_gltf(out));
  }
}

// The slerp's own rotation keys, LINEAR; left empty (to be baked) when a half turn's
// midpoint is too close to its keys for floats.
void exact_rotation(const Interpolator& interpolator, const std::vector<float>& key_times,
                    double start, GltfChannel& rotation) {
  const Track& track = interpolator.track();
  Quat previous;
  const auto add_key = [&](float time, Quat q) {
    previous = rotation.times.empty() ? q : same_hemisphere(q, previous);
    rotation.times.push_back(time);
    append(rotation.values, previous);
  };
  for (std::size_t k = 0; k < track.size(); ++k) {
    add_key(key_times[k], to_gltf(track.orientation(k)));
    if (k + 1 == track.size()) break;
    // Keys a half turn apart have no shorter arc: glTF's slerp turns by the sign of
    // their dot product, which rounding to floats may give either way. The curve's
    // own midpoint makes two quarter turns that say which way keyframe turns, and
    // the channel stays exact (a slerp's sub-arcs are the slerps of their ends).
    if (std::fabs(dot(track.orientation(k), track.orientation(k + 1))) < kHalfTurnDot) {
      add_key(to_float((track.time(k) + track.time(k + 1)) / 2 - start),
              to_gltf(interpolator.orientation(k, 0.5)));
    }
  }
  rotation.exact = true;
  for (std::size_t k = 1; k < rotation.times.size(); ++k) {
    rotation.exact = rotation.exact && rotation.times[k] > rotation.times[k - 1];
  }
  if (!rotation.exact) {
    // A midpoint too close to its keys for floats: bake after all.
    rotation.times.clear();
    rotation.values.clear();
  }
}

// One object's channels that are its curves themselves; the others stay empty, to be
// baked frame by frame. `start`: the first frame's time, glTF's 0 (a scene's object may
// start later, and holds its first key's pose until then, as glTF holds a channel).
GltfObjectChannels object_channels(const PlannedObject& object, double start, bool bake) {
  GltfObjectChannels channels;
  channels.name = object.name;
  channels.rotation.width = 4;
  const Interpolator& interpolator = *object.interpolator;
  const Track& track = interpolator.track();
  const InterpolationOptions& options = interpolator.options();
  std::vector<float> key_times;
  bool keys_apart = true;
  for (std::size_t k = 0; k < track.size(); ++k) {
    key_times.push_back(to_float(track.time(k) - start));
    if (k > 0 && !(key_times[k] > key_times[k - 1])) keys_apart = false;
  }
  // u linear in t in every segment: the curves are then functions of t that glTF's
  // interpolation can be made to follow exactly.
  const bool linear_timing =
      options.ease.is_linear() && options.speed == SpeedMode::keys && keys_apart && !bake;
  if (linear_timing) exact_translation(interpolator, key_times, channels.translation);
  if (linear_timing && options.rotation == RotationMode::slerp && !options.spins) {
    exact_rotation(interpolator, key_times, start, channels.rotation);
  }
  return channels;
}

}  // namespace

GltfRecorder::GltfRecorder(const std::deque<PlannedObject>& objects, const FrameTiming& timing,
                           double aspect, bool bake)
    : frame_times_(frame_times(timing)) {
  animation_.aspect = aspect;
  for (const PlannedObject& object : objects) {
    animation_.objects.push_back(object_channels(object, timing.start, bake));
    radii_.push_back(object.radius);
  }
  last_objects_.resize(objects.size());
  animation_.camera_rotation.width = 4;
}

void GltfRecorder::add_frame(const FrameState& frame) {
  const bool first = frame.index == 0;
  for (std::size_t i = 0; i < animation_.objects.size(); ++i) {
    GltfObjectChannels& object = animation_.objects[i];
    const Pose& pose = frame.poses[i];
    if (!object.translation.exact) append(object.translation.values, to_gltf(pose.position));
    if (!object.rotation.exact) {
      const Quat q = to_gltf(pose.orientation);
      last_objects_[i] = first ? q : same_hemisphere(q, last_objects_[i]);
      append(object.rotation.values, last_objects_[i]);
    }
    const double distance = length(frame.camera.location - pose.position);
    const bool first_seen = first && i == 0;
    nearest_ = first_seen ? distance - radii_[i] : std::fmin(nearest_, distance - radii_[i]);
    farthest_ = first_seen ? distance + radii_[i] : std::fmax(farthest_, distance + radii_[i]);
  }
  append(animation_.camera_translation.values, to_gltf(frame.camera.location));
  const Quat c = gltf_camera_rotation(frame.camera);
  last_camera_ = first ? c : same_hemisphere(c, last_camera_);
  append(animation_.camera_rotation.values, last_camera_);
  // glTF's yfov is vertical; POV-Ray's angle spans the width (`right` = aspect).
  const double yfov =
      vertical_fov(degrees_to_radians(frame.camera.angle_degrees), animation_.aspect);
  if (first) animation_.yfov = yfov;
  yfovs_.push_back(to_float(yfov));
}

GltfAnimation GltfRecorder::finish() {
  GltfAnimation& a = animation_;
  std::vector<GltfChannel*> channels = {&a.camera_translation, &a.camera_rotation};
  for (GltfObjectChannels& object : a.objects) {
    channels.push_back(&object.translation);
    channels.push_back(&object.rotation);
  }
  for (GltfChannel* baked : channels) {
    if (!baked->exact) baked->times = frame_times_;
  }
  bool zooms = false;
  for (float yfov : yfovs_)
    zooms = zooms || std::fabs(yfov - yfovs_[0]) > kZoomTolerance * yfovs_[0];
  if (zooms) {
    GltfChannel yfov;
    yfov.width = 1;
    yfov.times = frame_times_;
    yfov.values = yfovs_;
    a.camera_yfov = std::move(yfov);
  }
  // Clip planes about the objects as the camera sees them in every frame: from half
  // the nearest gap between the camera and any object's sphere (the camera is always
  // outside them) to twice the farthest reach of any sphere. A viewer's own camera
  // chooses its own.
  const double smallest = *std::min_element(radii_.begin(), radii_.end());
  a.znear = nearest_ > 0 ? nearest_ / 2 : 1e-3 * smallest;
  a.zfar = 2 * farthest_;
  return std::move(animation_);
}

}  // namespace keyframe
