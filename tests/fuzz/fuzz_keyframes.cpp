// Fuzz entry point for parsing and validation, and for everything a valid track
// then goes through: interpolation in every mode, sampling, the camera and the scene
// writer. The same bytes are also read as a timing table and as an --ease value.
//
// A crash is any of: a sanitizer report, an uncaught exception (write_scene throws
// on a non-finite number), or a broken invariant checked below (__builtin_trap).
// libFuzzer links it with its own main (`make fuzz`); replay_main.cpp runs it over
// saved inputs in ctest.
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>

#include "keyframe/camera.hpp"
#include "keyframe/easing.hpp"
#include "keyframe/sampler.hpp"
#include "keyframe/scene_writer.hpp"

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
  const std::optional<Ease> table = parse_ease_table(text, diagnostics);
  check_diagnostics(diagnostics);
  std::string error;
  const std::optional<Ease> spec = parse_ease_spec(text, error);
  for (const std::optional<Ease>* ease : {&table, &spec}) {
    if (!*ease) continue;
    require((**ease)(0) == 0 && (**ease)(1) == 1);
    for (int i = 0; i <= 64; ++i) {
      const double y = (**ease)(i / 64.0);
      require(y >= kEaseLowestY - 1e-9 && y <= kEaseHighestY + 1e-9);
    }
  }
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
  PathBoundsBuilder builder;
  for (std::uint64_t i = 0; i < timing->count; ++i) builder.add_to_box(sampler.position(timing->time(i)));
  builder.finish_box();
  for (std::uint64_t i = 0; i < timing->count; ++i) builder.add_to_radius(sampler.position(timing->time(i)));

  SceneSettings scene;
  scene.template_include = "default.inc";
  scene.camera_settings.mode = (h >> 10) & 1 ? CameraMode::fixed : CameraMode::track;
  scene.frame_count = timing->count;
  scene.path = builder.bounds();
  scene.camera = place_camera(scene.path, scene.camera_settings);
  std::string text;
  for (std::uint64_t i = 0; i < timing->count; ++i) {
    FrameState frame;
    frame.index = i;
    frame.time = timing->time(i);
    frame.pose = sampler.pose(frame.time);
    require(std::fabs(length(frame.pose.orientation) - 1) < 1e-9);
    write_scene(text, scene, frame);  // throws on anything not finite
  }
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
