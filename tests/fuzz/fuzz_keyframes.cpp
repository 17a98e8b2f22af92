// Fuzz entry point for parsing and validation, and for everything a valid track
// then goes through: interpolation in every mode, sampling, the camera, the scene
// writer and the glTF channels. The same bytes are also read as a timing table, as an --ease value,
// as a camera path and as a scene file.
//
// A crash is any of: a sanitizer report, an uncaught exception (write_scene throws
// on a non-finite number), or a broken invariant checked below (__builtin_trap).
// libFuzzer links it with its own main (`make fuzz`); replay_main.cpp runs it over
// saved inputs in ctest.
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <deque>
#include <optional>
#include <string>
#include <string_view>

#include "keyframe/camera/camera.hpp"
#include "keyframe/gltf/gltf_animation.hpp"
#include "keyframe/input/camera_keys.hpp"
#include "keyframe/input/scene_file.hpp"
#include "keyframe/motion/easing.hpp"
#include "keyframe/motion/sampler.hpp"
#include "keyframe/output/scene_writer.hpp"

namespace {

using namespace keyframe;

// Every mode must be reachable from some input, and the same input must always
// choose the same modes (so a crash replays): the modes come from a hash of the bytes.
std::uint32_t fnv1a(std::string_view text) {
  std::uint32_t h = 2166136261u;
  for (const char c : text) h = (h ^ static_cast<unsigned char>(c)) * 16777619u;
  return h;
}

void require(bool condition) {
  if (!condition) __builtin_trap();
}

void check_diagnostics(const Diagnostics& diagnostics) {
  for (const Diagnostic& d : diagnostics.items()) {
    require(d.where.line >= 1 && d.where.column >= 1);
    require(!d.message.empty());
    // One readable line each: quoted bytes are escaped.
    require(diagnostics.format(d).find('\n') == std::string::npos);
  }
}

void fuzz_ease(std::string_view text) {
  Diagnostics diagnostics("table");
  std::optional<EaseTable> points = parse_ease_table(text, diagnostics);
  check_diagnostics(diagnostics);
  const std::optional<Ease> table =
      points ? std::optional<Ease>(make_ease(std::move(*points))) : std::nullopt;
  std::string error;
  const std::optional<EaseSpec> parsed = parse_ease_spec(text, error);
  const std::optional<Ease> spec = parsed ? std::optional<Ease>(make_ease(*parsed)) : std::nullopt;
  for (const std::optional<Ease>* ease : {&table, &spec}) {
    if (!*ease) continue;
    require((**ease)(0) == 0 && (**ease)(1) == 1);
    for (int i = 0; i <= 64; ++i) {
      const double y = (**ease)(i / 64.0);
      require(y >= kEaseLowestY - 1e-9 && y <= kEaseHighestY + 1e-9);
    }
  }
}

// The same bytes as a camera path (--camera path:FILE).
void fuzz_camera_path(std::string_view text) {
  Diagnostics diagnostics("camera");
  const RawKeyframes raw = parse_camera_keys(text, diagnostics);
  check_diagnostics(diagnostics);
  if (diagnostics.has_errors()) return;
  const std::optional<CameraPath> path =
      build_camera_path(raw, TranslationMode::catmull_rom, diagnostics);
  check_diagnostics(diagnostics);
  require(path.has_value() != diagnostics.has_errors());
  if (!path) return;
  for (std::size_t k = 0; k < path->keys().size() && k < 64; ++k) {
    const Vec3 p = path->position(path->keys().time(k));
    require(std::isfinite(p.x) && std::isfinite(p.y) && std::isfinite(p.z));
  }
}

// What glTF requires of a channel: times that increase, from 0, a value (three for a
// CUBICSPLINE) a time, unit quaternions; and every baked channel one key a frame.
void check_gltf(const GltfAnimation& a, std::uint64_t frames) {
  for (const GltfChannel* c : {&a.objects.at(0).translation, &a.objects.at(0).rotation,
                               &a.camera_translation, &a.camera_rotation}) {
    require(!c->times.empty() && c->times[0] == 0);
    for (std::size_t k = 1; k < c->times.size(); ++k) require(c->times[k] > c->times[k - 1]);
    const std::size_t per_key = static_cast<std::size_t>(c->width) *
                                (c->interpolation == GltfInterpolation::cubic_spline ? 3 : 1);
    require(c->values.size() == per_key * c->times.size());
    require(c->exact || c->times.size() == frames);
    if (c->width == 4) {
      for (std::size_t i = 0; i < c->values.size(); i += 4) {
        const double n = std::hypot(std::hypot(c->values[i], c->values[i + 1]),
                                    std::hypot(c->values[i + 2], c->values[i + 3]));
        require(std::fabs(n - 1) < 1e-5);
      }
    }
  }
  require(a.znear > 0 && a.zfar > a.znear && a.yfov > 0 && a.yfov < kPi);
}

// Every object a scene file gives obeys the file's rules; one read without errors holds
// at least one object, one of them framed, and is_scene_file() says it is a scene file.
void fuzz_scene_file(std::string_view text) {
  Diagnostics diagnostics("scene.txt");
  const SceneFile scene = parse_scene_file(text, diagnostics);
  check_diagnostics(diagnostics);
  require(diagnostics.has_errors() || !scene.objects.empty());
  bool framed = false;
  for (const SceneObject& object : scene.objects) {
    require(!object.name.empty() && object.name.size() <= kMaxObjectNameLength);
    require(!object.keys.path.empty() && object.where.line >= 1);
    require(!object.radius || (std::isfinite(*object.radius) && *object.radius > 0));
    require(std::isfinite(object.weight) && object.weight >= 0);
    framed = framed || object.weight > 0;
  }
  require(diagnostics.has_errors() || (framed && is_scene_file(text)));
}

void fuzz_track(const Track& track, std::uint32_t h) {
  InterpolationOptions options;
  options.translation = static_cast<TranslationMode>((h >> 2) % 4);
  options.rotation = static_cast<RotationMode>((h >> 4) % 3);
  options.speed = (h >> 6) & 1 ? SpeedMode::constant : SpeedMode::keys;
  options.ease_scope = (h >> 7) & 1 ? EaseScope::whole : EaseScope::segment;
  options.spins = (h & 1) != 0;
  switch ((h >> 8) % 3) {
    case 1:
      options.ease = Ease::cubic_bezier(0.3, -0.4, 0.6, 1.4);
      break;
    case 2:
      options.ease = Ease::monotone_table({0, 0.3, 0.6, 1}, {0, -1, 2, 1});
      break;
  }
  const Interpolator interpolator(track, options);

  // At most 64 frames, whatever the duration.
  const double duration = track.end_time() - track.start_time();
  const double fps = duration > 0 ? std::fmin(30, 63 / duration) : 30;
  const std::optional<FrameTiming> timing =
      frame_timing(track.start_time(), track.end_time(), fps, 1000);
  require(timing.has_value() && timing->count >= 1 && timing->count <= 64);

  Sampler sampler(interpolator);
  CameraSettings camera;
  // frame, chase, track, fixed; the keyed path is fuzzed through its parser below.
  camera.mode = static_cast<CameraMode>((h >> 10) % 4);
  camera.smooth_seconds = (h >> 12) & 1 ? 0.5 : 0;
  camera.framing = (h >> 13) & 1 ? 0.4 : 0.95;
  SceneSettings scene;
  scene.template_include = "default.inc";
  scene.frame_count = timing->count;
  const CameraTarget target = CameraTarget::single(interpolator, camera.object_radius);
  scene.path = sample_path_bounds(target, *timing);
  // Half the inputs blurred, with a whole-interval shutter: sub-frames reach half a
  // frame before the first frame and after the last.
  if ((h >> 14) & 1) scene.blur = {3, 1.0};
  // The planner checks every view, frames and sub-frames, before any is taken: `track`
  // and `fixed` stand still and may refuse an object that comes too near (the run then
  // says so and writes nothing); the cameras that travel with it never may.
  std::optional<CameraPlanner> plan;
  try {
    plan.emplace(target, *timing, camera, scene.path, nullptr, scene.blur);
  } catch (const CameraError&) {
    require(camera.mode == CameraMode::track || camera.mode == CameraMode::fixed);
    return;
  }
  CameraPlanner& planner = *plan;
  CameraPlanner subframe_planner = planner;
  Sampler subframe_sampler(interpolator);
  scene.camera_min = planner.location_min();
  scene.camera_max = planner.location_max();
  std::string text;
  std::deque<PlannedObject> objects(1);  // the input alone, as a key file is
  objects[0].radius = camera.object_radius;
  objects[0].track = track;
  objects[0].interpolator.emplace(*objects[0].track, options);
  GltfRecorder gltf(objects, *timing, camera.aspect());
  for (std::uint64_t i = 0; i < timing->count; ++i) {
    FrameState frame;
    frame.index = i;
    frame.time = timing->time(i);
    frame.poses = {sampler.pose(frame.time)};
    require(std::fabs(length(frame.poses[0].orientation) - 1) < 1e-9);
    frame.camera = planner.view(frame.time, {frame.poses[0].position});
    // The camera stays outside the object, with a lens POV-Ray takes.
    require(camera.mode == CameraMode::fixed ||
            length(frame.camera.location - frame.poses[0].position) > camera.object_radius);
    require(frame.camera.angle_degrees > 0 && frame.camera.angle_degrees < 180);
    write_scene(text, scene, {}, frame);  // throws on anything not finite
    gltf.add_frame(frame);                // so does this
    for (int k = 0; scene.blur.enabled() && k < scene.blur.subframes; ++k) {
      FrameState sub = frame;
      sub.subframe = k;
      sub.time = subframe_time(*timing, i, scene.blur, k);
      sub.poses = {subframe_sampler.pose(sub.time)};
      sub.camera = subframe_planner.view(sub.time, {sub.poses[0].position});
      require(camera.mode == CameraMode::fixed ||
              length(sub.camera.location - sub.poses[0].position) > camera.object_radius);
      write_scene(text, scene, {}, sub);
    }
  }
  check_gltf(gltf.finish(), timing->count);
  // Both ends and around every key, as the tests do.
  for (std::size_t k = 0; k < track.size(); ++k) {
    for (const double d : {-1e-9, 0.0, 1e-9}) {
      const Pose pose = sampler.pose(track.time(k) + d);
      require(std::isfinite(pose.position.x) && std::isfinite(pose.position.y) &&
              std::isfinite(pose.position.z));
      require(std::fabs(length(pose.orientation) - 1) < 1e-9);
    }
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  const std::uint32_t h = fnv1a(text);
  fuzz_ease(text);
  fuzz_camera_path(text);
  fuzz_scene_file(text);

  Diagnostics diagnostics("fuzz.key");
  const RawKeyframes raw = parse_keyframes(text, diagnostics);
  check_diagnostics(diagnostics);
  require(diagnostics.has_errors() || raw.keys.size() <= size / 15 + 1);  // 8 numbers, 7 separators
  if (diagnostics.has_errors()) return 0;
  TrackOptions track_options;
  track_options.spins = (h & 1) != 0;
  track_options.angle_unit = (h >> 1) & 1 ? AngleUnit::radians : AngleUnit::degrees;
  const std::optional<Track> track = build_track(raw, track_options, diagnostics);
  check_diagnostics(diagnostics);
  require(track.has_value() != diagnostics.has_errors());
  // Many keys only make each run slow; the parser has seen them all already.
  if (track && track->size() <= 256) fuzz_track(*track, h);
  return 0;
}
