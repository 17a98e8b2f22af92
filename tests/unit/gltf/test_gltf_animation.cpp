// The glTF channels: the axes, which channels are exact, and glTF's own interpolation
// (written out here from the glTF 2.0 specification, Appendix C) over them against
// keyframe's curves.
#include <gtest/gtest.h>

#include <cmath>
#include <deque>
#include <functional>
#include <string>

#include "keyframe/gltf/gltf_animation.hpp"
#include "track_support.hpp"

namespace keyframe {
namespace {

using test::make_track;
using test::near_vec;
using test::same_rotation;

// glTF keeps 32-bit floats: about 6e-8 of a value, a few times over for a formula.
constexpr double kFloatTolerance = 1e-6;  // relative to the values' scale

// Uneven durations (0.5, 1.5, 0.25, 1.75 s) so that a time-scaled tangent shows.
const char* const kUneven =
    "0.5, 0,0,0, 0,1,0, 0\n"
    "1.0, 2,1,0, 0,1,0, 60\n"
    "2.5, 3,-1,2, 1,1,0, 150\n"
    "2.75, 5,0,1, 0,0,1, 30\n"
    "4.5, 4,2,-3, 1,0,0, 270\n";

Mat3 mirror_z() {
  Mat3 m;
  m.m[2][2] = -1;
  return m;
}
Mat3 multiply(const Mat3& a, const Mat3& b) {
  Mat3 r;
  for (int i = 0; i < 3; ++i) {
    for (int j = 0; j < 3; ++j) {
      r.m[i][j] = 0;
      for (int k = 0; k < 3; ++k) r.m[i][j] += a.m[i][k] * b.m[k][j];
    }
  }
  return r;
}

Vec3 vec_at(const std::vector<float>& v, std::size_t i) { return {v[i], v[i + 1], v[i + 2]}; }
Quat quat_at(const std::vector<float>& v, std::size_t i) {
  return {v[i + 3], v[i], v[i + 1], v[i + 2]};  // glTF's x, y, z, w
}

// glTF's interval search: the key k with times[k] <= t < times[k+1], and s in [0, 1].
std::pair<std::size_t, double> find_interval(const std::vector<float>& times, double t) {
  std::size_t k = 0;
  while (k + 2 < times.size() && times[k + 1] <= t) ++k;
  const double s = (t - times[k]) / (static_cast<double>(times[k + 1]) - times[k]);
  return {k, std::fmin(1.0, std::fmax(0.0, s))};
}

// glTF LINEAR on a translation.
Vec3 gltf_lerp(const GltfChannel& c, double t) {
  const auto [k, s] = find_interval(c.times, t);
  return vec_at(c.values, 3 * k) * (1 - s) + vec_at(c.values, 3 * (k + 1)) * s;
}

// glTF LINEAR on a rotation: slerp, as Appendix C writes it (the shorter arc).
Quat gltf_slerp(const GltfChannel& c, double t) {
  const auto [k, s] = find_interval(c.times, t);
  const Quat a = quat_at(c.values, 4 * k), b = quat_at(c.values, 4 * (k + 1));
  const double d = dot(a, b);
  const double angle = std::acos(std::fmin(1.0, std::fabs(d)));
  if (angle < 1e-9) return normalized(a * (1 - s) + b * s);
  const double sign = d < 0 ? -1 : 1;
  return (a * std::sin(angle * (1 - s)) + b * (sign * std::sin(angle * s))) * (1 / std::sin(angle));
}

// glTF CUBICSPLINE: in-tangent a, value v, out-tangent b per key, per second.
Vec3 gltf_cubic(const GltfChannel& c, double t) {
  const auto [k, s] = find_interval(c.times, t);
  const double td = static_cast<double>(c.times[k + 1]) - c.times[k];
  const Vec3 v0 = vec_at(c.values, 9 * k + 3), b0 = vec_at(c.values, 9 * k + 6);
  const Vec3 a1 = vec_at(c.values, 9 * (k + 1)), v1 = vec_at(c.values, 9 * (k + 1) + 3);
  const double s2 = s * s, s3 = s2 * s;
  return v0 * (2 * s3 - 3 * s2 + 1) + b0 * (td * (s3 - 2 * s2 + s)) + v1 * (-2 * s3 + 3 * s2) +
         a1 * (td * (s3 - s2));
}

struct Run {
  Track track;
  Interpolator interpolator;
  FrameTiming timing;
  GltfAnimation animation;
};

// The lens of frame i at time t, degrees.
using Lens = std::function<double(std::uint64_t i, double t)>;
const Lens kFixedLens = [](std::uint64_t, double) { return 40.0; };
const Lens kZoomingLens = [](std::uint64_t, double t) { return 30 + 10 * std::sin(t); };

// One object of a plan, named `name`, over the interpolator's track and options.
void add_object(std::deque<PlannedObject>& objects, const Interpolator& interpolator,
                const std::string& name = "object", double radius = 1) {
  PlannedObject& object = objects.emplace_back();
  object.name = name;
  object.radius = radius;
  object.track = interpolator.track();
  object.interpolator.emplace(*object.track, interpolator.options());
}
std::deque<PlannedObject> one_object(const Interpolator& interpolator) {
  std::deque<PlannedObject> objects;
  add_object(objects, interpolator);
  return objects;
}

// Records every frame of the objects, with a camera that stands still, looks at the
// first and has `lens`.
GltfAnimation record_all(const std::deque<PlannedObject>& objects, const FrameTiming& timing,
                         const Lens& lens = kFixedLens) {
  GltfRecorder recorder(objects, timing, 4.0 / 3);
  std::vector<Sampler> samplers;
  for (const PlannedObject& object : objects) samplers.emplace_back(*object.interpolator);
  for (std::uint64_t i = 0; i < timing.count; ++i) {
    FrameState frame;
    frame.index = i;
    frame.time = timing.time(i);
    for (Sampler& sampler : samplers) frame.poses.push_back(sampler.pose(frame.time));
    frame.camera.location = {0, 3, -20};
    frame.camera.look_at = frame.poses[0].position;
    frame.camera.sky = {0, 1, 0};
    frame.camera.angle_degrees = lens(i, frame.time);
    recorder.add_frame(frame);
  }
  return recorder.finish();
}

GltfAnimation record(const Interpolator& interpolator, const FrameTiming& timing,
                     const Lens& lens = kFixedLens) {
  return record_all(one_object(interpolator), timing, lens);
}

FrameTiming timing_of(const Track& track, double fps) {
  return *frame_timing(track.start_time(), track.end_time(), fps, 1'000'000);
}

TEST(GltfAxes, MirrorsPointsAndConjugatesRotationsByTheMirror) {
  EXPECT_TRUE(near_vec(to_gltf(Vec3{1, 2, 3}), {1, 2, -3}, 0));
  test::Random random;
  const Mat3 m = mirror_z();
  for (int i = 0; i < 200; ++i) {
    const Quat q = random.rotation();
    const Mat3 expected = multiply(multiply(m, rotation_matrix(q)), m);
    const Mat3 got = rotation_matrix(to_gltf(q));
    for (int r = 0; r < 3; ++r) {
      for (int c = 0; c < 3; ++c) EXPECT_NEAR(got.m[r][c], expected.m[r][c], 1e-12);
    }
  }
}

// A glTF camera looks down its -z with +y up and +x right; mirrored back, those must
// be POV-Ray's view direction, up (d x right) and right (sky x d).
TEST(GltfAxes, CameraRotationSeesWhatPovRaysLookAtCameraSees) {
  test::Random random;
  for (int i = 0; i < 500; ++i) {
    CameraView view;
    view.location = random.unit_vector() * random.uniform(0.1, 1e5);
    view.look_at = view.location + random.unit_vector() * random.uniform(1e-3, 1e3);
    view.sky = random.unit_vector();
    const Vec3 d = normalized(view.look_at - view.location);
    if (length(cross(view.sky, d)) < 0.05) continue;  // POV-Ray itself is unsure there
    const Vec3 right = normalized(cross(view.sky, d)), up = cross(d, right);
    const Quat q = gltf_camera_rotation(view);
    EXPECT_NEAR(length(q), 1, 1e-12);
    EXPECT_TRUE(near_vec(to_gltf(rotate(q, {0, 0, -1})), d, 1e-12));
    EXPECT_TRUE(near_vec(to_gltf(rotate(q, {0, 1, 0})), up, 1e-12));
    EXPECT_TRUE(near_vec(to_gltf(rotate(q, {1, 0, 0})), right, 1e-12));
  }
}

TEST(GltfChannels, LinearAndSlerpAreTheKeysThemselves) {
  const Track track = make_track(kUneven);
  const Interpolator interpolator(track, {});
  const FrameTiming timing = timing_of(track, 30);
  const GltfAnimation a = record(interpolator, timing);
  for (const GltfChannel* c : {&a.objects[0].translation, &a.objects[0].rotation}) {
    EXPECT_TRUE(c->exact);
    EXPECT_EQ(c->interpolation, GltfInterpolation::linear);
    ASSERT_EQ(c->key_count(), track.size());
    for (std::size_t k = 0; k < track.size(); ++k) {
      EXPECT_EQ(c->times[k], static_cast<float>(track.time(k) - track.start_time()));
    }
  }
  for (std::size_t k = 0; k < track.size(); ++k) {
    EXPECT_TRUE(near_vec(vec_at(a.objects[0].translation.values, 3 * k), to_gltf(track.position(k)),
                         kFloatTolerance * 5));
    EXPECT_TRUE(same_rotation(quat_at(a.objects[0].rotation.values, 4 * k),
                              to_gltf(track.orientation(k)), kFloatTolerance));
    // One hemisphere after another: the short way in every viewer.
    if (k > 0) {
      EXPECT_GE(dot(quat_at(a.objects[0].rotation.values, 4 * k),
                    quat_at(a.objects[0].rotation.values, 4 * (k - 1))),
                0);
    }
  }
  // glTF's interpolation of them is keyframe's, between the frames too.
  Sampler sampler(interpolator);
  for (double t = track.start_time(); t <= track.end_time(); t += 0.0037) {
    const Pose pose = sampler.pose(t);
    const double g = t - track.start_time();
    EXPECT_TRUE(near_vec(gltf_lerp(a.objects[0].translation, g), to_gltf(pose.position),
                         kFloatTolerance * 5))
        << "t = " << t;
    EXPECT_TRUE(same_rotation(gltf_slerp(a.objects[0].rotation, g), to_gltf(pose.orientation),
                              kFloatTolerance))
        << "t = " << t;
  }
}

// Keys a half turn apart: glTF's slerp has no shorter arc to take, so the curve's own
// midpoint goes between them, and glTF's interpolation then turns keyframe's way. The
// midpoint is at the middle of its keys' times, counted from the first key like every
// other time of the asset, also when the keys start late.
TEST(GltfChannels, AHalfTurnGetsItsMidpoint) {
  for (const char* keys : {"0, 0,0,0, 0,1,0, 0\n"
                           "2, 1,0,0, 0,1,0, 180\n"
                           "3, 2,0,0, 0,1,0, 270\n",
                           "5, 0,0,0, 0,1,0, 0\n"
                           "7, 1,0,0, 0,1,0, 180\n"
                           "8, 2,0,0, 0,1,0, 270\n"}) {
    const Track track = make_track(keys);
    const Interpolator interpolator(track, {});
    const GltfAnimation a = record(interpolator, timing_of(track, 30));
    const GltfChannel& r = a.objects[0].rotation;
    ASSERT_TRUE(r.exact);
    // The quarter turn from 180 to 270 degrees is not split.
    EXPECT_EQ(r.times, (std::vector<float>{0, 1, 2, 3})) << keys;
    Sampler sampler(interpolator);
    for (double t = 0; t <= 3; t += 0.01) {
      EXPECT_TRUE(same_rotation(gltf_slerp(r, t),
                                to_gltf(sampler.pose(t + track.start_time()).orientation),
                                kFloatTolerance))
          << "t = " << t << " after " << track.start_time();
    }
    // The translation keeps only the keys.
    EXPECT_EQ(a.objects[0].translation.key_count(), 3u);
  }
}

// Every Catmull-Rom kind, with either tangents, is glTF's CUBICSPLINE exactly: at the
// keys, just before and after them, and everywhere between.
TEST(GltfChannels, EveryCatmullRomIsACubicSplineWithItsExactTangents) {
  const Track track = make_track(kUneven);
  for (TranslationMode mode :
       {TranslationMode::catmull_rom, TranslationMode::centripetal, TranslationMode::chordal}) {
    for (TangentMode tangents : {TangentMode::keys, TangentMode::time}) {
      InterpolationOptions options;
      options.translation = mode;
      options.tangents = tangents;
      const Interpolator interpolator(track, options);
      const GltfAnimation a = record(interpolator, timing_of(track, 24));
      const GltfChannel& c = a.objects[0].translation;
      ASSERT_TRUE(c.exact);
      ASSERT_EQ(c.interpolation, GltfInterpolation::cubic_spline);
      ASSERT_EQ(c.key_count(), track.size());
      ASSERT_EQ(c.values.size(), 9 * track.size());
      Sampler sampler(interpolator);
      std::vector<double> times;
      for (double t = track.start_time(); t < track.end_time(); t += 0.0041) times.push_back(t);
      for (std::size_t k = 0; k < track.size(); ++k) {
        for (double eps : {-1e-4, 0.0, 1e-4}) times.push_back(track.time(k) + eps);
      }
      for (double t : times) {
        t = std::fmin(std::fmax(t, track.start_time()), track.end_time());
        EXPECT_TRUE(near_vec(gltf_cubic(c, t - track.start_time()), to_gltf(sampler.position(t)),
                             kFloatTolerance * 10))
            << "mode " << static_cast<int>(mode) << ", tangents " << static_cast<int>(tangents)
            << ", t = " << t;
      }
    }
  }
}

TEST(GltfChannels, WhatGltfCannotSayIsBakedAtTheFrames) {
  const Track track = make_track(kUneven);
  const Track spin =
      make_track("0, 0,0,0, 0,1,0, 0\n1, 1,0,0, 0,1,0, 720\n", {AngleUnit::degrees, true});
  struct Case {
    const char* name;
    const Track* track;
    InterpolationOptions options;
    bool translation_exact, rotation_exact;
  };
  InterpolationOptions bezier, squad, eased, whole, constant, spins, cubic_eased;
  bezier.rotation = RotationMode::bezier;
  squad.rotation = RotationMode::squad;
  eased.ease = Ease::cubic_bezier(0.42, 0, 0.58, 1);
  whole.ease = Ease::cubic_bezier(0.42, 0, 1, 1);
  whole.ease_scope = EaseScope::whole;
  constant.speed = SpeedMode::constant;
  spins.spins = true;
  cubic_eased.translation = TranslationMode::catmull_rom;
  cubic_eased.ease = Ease::cubic_bezier(0, 0, 0.58, 1);
  const Case cases[] = {
      {"bezier", &track, bezier, true, false},
      {"squad", &track, squad, true, false},
      {"eased", &track, eased, false, false},
      {"whole", &track, whole, false, false},
      {"constant", &track, constant, false, false},
      {"spins", &spin, spins, true, false},
      {"catmull-rom eased", &track, cubic_eased, false, false},
  };
  for (const Case& c : cases) {
    const Interpolator interpolator(*c.track, c.options);
    const FrameTiming timing = timing_of(*c.track, 30);
    const GltfAnimation a = record(interpolator, timing);
    EXPECT_EQ(a.objects[0].translation.exact, c.translation_exact) << c.name;
    EXPECT_EQ(a.objects[0].rotation.exact, c.rotation_exact) << c.name;
    Sampler sampler(interpolator);
    for (const GltfChannel* baked : {&a.objects[0].translation, &a.objects[0].rotation,
                                     &a.camera_translation, &a.camera_rotation}) {
      if (baked->exact) continue;
      EXPECT_EQ(baked->interpolation, GltfInterpolation::linear) << c.name;
      ASSERT_EQ(baked->key_count(), timing.count) << c.name;
      for (std::uint64_t i = 0; i < timing.count; ++i) {
        EXPECT_EQ(baked->times[i], static_cast<float>(static_cast<double>(i) / timing.fps));
      }
    }
    if (!a.objects[0].rotation.exact) {
      for (std::uint64_t i = 0; i < timing.count; ++i) {
        EXPECT_TRUE(same_rotation(quat_at(a.objects[0].rotation.values, 4 * i),
                                  to_gltf(sampler.pose(timing.time(i)).orientation),
                                  kFloatTolerance))
            << c.name << " frame " << i;
        if (i > 0) {
          EXPECT_GE(dot(quat_at(a.objects[0].rotation.values, 4 * i),
                        quat_at(a.objects[0].rotation.values, 4 * (i - 1))),
                    0);
        }
      }
    }
  }
}

// Keys closer than a float can tell apart are baked; frames that close cannot be.
TEST(GltfChannels, TimesAFloatCannotTellApart) {
  const Track close =
      make_track("0, 0,0,0, 0,1,0, 0\n1000, 1,0,0, 0,1,0, 10\n1000.00001, 2,0,0, 0,1,0, 20\n");
  const Interpolator interpolator(close, {});
  const GltfAnimation a = record(interpolator, timing_of(close, 1));
  EXPECT_FALSE(a.objects[0].translation.exact);
  EXPECT_FALSE(a.objects[0].rotation.exact);

  // A float holds every whole number up to 2^24, not 2^24 + 1: at 1 fps, frames
  // 2^24 and 2^24 + 1 would share a time (--max-frames allows that many).
  const std::uint64_t whole = std::uint64_t{1} << 24;
  const Track day = make_track("0, 0,0,0, 0,1,0, 0\n20000000, 1,0,0, 0,1,0, 10\n");
  const Interpolator slow(day, {});
  EXPECT_THROW(GltfRecorder(one_object(slow), FrameTiming{0, 1, whole + 2}, 1), GltfError);
  EXPECT_NO_THROW(GltfRecorder(one_object(slow), FrameTiming{0, 1, 1000}, 1));
}

TEST(GltfChannels, TheLensZoomsOnlyWhenTheAngleChanges) {
  const Track track = make_track(kUneven);
  const Interpolator interpolator(track, {});
  const FrameTiming timing = timing_of(track, 30);
  const GltfAnimation still = record(interpolator, timing, kFixedLens);
  EXPECT_FALSE(still.camera_yfov.has_value());
  EXPECT_NEAR(still.yfov, 2 * std::atan(std::tan(degrees_to_radians(40) / 2) / (4.0 / 3)), 1e-15);
  const GltfAnimation zoom = record(interpolator, timing, kZoomingLens);
  ASSERT_TRUE(zoom.camera_yfov.has_value());
  ASSERT_EQ(zoom.camera_yfov->key_count(), timing.count);
  for (std::uint64_t i = 0; i < timing.count; ++i) {
    const double angle = 30 + 10 * std::sin(timing.time(i));
    EXPECT_NEAR(zoom.camera_yfov->values[i],
                2 * std::atan(std::tan(degrees_to_radians(angle) / 2) / (4.0 / 3)), 1e-6);
  }
  // The clip planes hold the object's sphere at every frame.
  Sampler sampler(interpolator);
  for (std::uint64_t i = 0; i < timing.count; ++i) {
    const double d = length(Vec3{0, 3, -20} - sampler.pose(timing.time(i)).position);
    EXPECT_LT(still.znear, d - 1);
    EXPECT_GT(still.zfar, d + 1);
  }
  EXPECT_GT(still.znear, 0);
}

TEST(GltfChannels, DescribeSaysWhichAreExactAndWhichBaked) {
  const Track track = make_track(kUneven);
  InterpolationOptions options;
  options.translation = TranslationMode::catmull_rom;
  options.rotation = RotationMode::bezier;
  const Interpolator interpolator(track, options);
  const GltfAnimation a = record(interpolator, timing_of(track, 10));
  EXPECT_EQ(a.describe(),
            "object translation exact (CUBICSPLINE, 5 keys), rotation baked (41 frames); camera "
            "baked (41 frames), yfov constant (30.5369 degrees)");
}

// A path from far away to close by the camera: the clip planes hold the object's
// sphere at its nearest as at its farthest.
TEST(GltfChannels, TheClipPlanesHoldTheObjectFromNearToFar) {
  const Track track = make_track(
      "0, 0,3,40, 0,1,0, 0\n"
      "2, 0,3,-16, 0,1,0, 0\n");
  const Interpolator interpolator(track, {});
  const FrameTiming timing = timing_of(track, 30);
  const GltfAnimation a = record(interpolator, timing);
  Sampler sampler(interpolator);
  for (std::uint64_t i = 0; i < timing.count; ++i) {
    const double d = length(Vec3{0, 3, -20} - sampler.pose(timing.time(i)).position);
    EXPECT_GT(a.znear, 0);
    EXPECT_LT(a.znear, d - 1) << "frame " << i;
    EXPECT_GT(a.zfar, d + 1) << "frame " << i;
  }
}

// A slight zoom, far below what the eye sees but far above float precision, is still a
// zoom: a constant yfov would be off the frames by more than glTF's floats.
TEST(GltfChannels, ASlightZoomIsStillAZoom) {
  const Track track = make_track(kUneven);
  const Interpolator interpolator(track, {});
  const FrameTiming timing = timing_of(track, 30);
  const GltfAnimation a = record(interpolator, timing, [&](std::uint64_t i, double) {
    return 40 + 0.004 * static_cast<double>(i) / timing.count;
  });
  ASSERT_TRUE(a.camera_yfov.has_value());
  EXPECT_EQ(a.camera_yfov->key_count(), timing.count);
}

// Several objects: each its own node's channels, from its own curve and options, exact
// or baked as it would be alone; the clip planes hold every object's sphere.
TEST(GltfChannels, EachObjectHasItsOwnChannels) {
  const Track uneven = make_track(kUneven);
  const Track late = make_track("1, 8,0,0, 0,1,0, 0\n2, 9,1,0, 1,0,0, 90\n3.5, 7,0,2, 0,0,1, 45\n");
  InterpolationOptions squad;
  squad.rotation = RotationMode::squad;
  const Interpolator a(uneven, {}), b(late, squad);
  std::deque<PlannedObject> objects;
  add_object(objects, a, "a", 1);
  add_object(objects, b, "b", 0.25);
  const FrameTiming timing = *frame_timing(0.5, 4.5, 30, 1'000'000);
  const GltfAnimation scene = record_all(objects, timing);
  ASSERT_EQ(scene.objects.size(), 2u);
  EXPECT_EQ(scene.objects[0].name, "a");
  EXPECT_EQ(scene.objects[1].name, "b");
  // a alone, recorded over the same frames, has the same channels.
  const GltfAnimation alone = record(a, timing);
  EXPECT_EQ(scene.objects[0].translation.values, alone.objects[0].translation.values);
  EXPECT_EQ(scene.objects[0].rotation.values, alone.objects[0].rotation.values);
  // b: its translation its keys, timed from the clip's first frame (at 0.5 s, a's first
  // key) like every channel; its squad baked, and held at its ends before its first
  // key and after its last.
  const GltfObjectChannels& second = scene.objects[1];
  ASSERT_TRUE(second.translation.exact);
  EXPECT_EQ(second.translation.times, (std::vector<float>{0.5f, 1.5f, 3}));
  EXPECT_TRUE(near_vec(vec_at(second.translation.values, 3), to_gltf(Vec3{9, 1, 0}), 1e-6));
  ASSERT_FALSE(second.rotation.exact);
  ASSERT_EQ(second.rotation.key_count(), timing.count);
  Sampler sampler(b);
  for (std::uint64_t i = 0; i < timing.count; ++i) {
    const double t = std::fmin(std::fmax(timing.time(i), late.start_time()), late.end_time());
    EXPECT_TRUE(same_rotation(quat_at(second.rotation.values, 4 * i),
                              to_gltf(sampler.pose(t).orientation), kFloatTolerance))
        << "frame " << i;
  }
  EXPECT_EQ(scene.describe(),
            "a translation exact (LINEAR, 5 keys), rotation exact (LINEAR, 5 keys); b translation "
            "exact (LINEAR, 3 keys), rotation baked (121 frames); camera baked (121 frames), yfov "
            "constant (30.5369 degrees)");
  for (std::uint64_t i = 0; i < timing.count; ++i) {
    for (const PlannedObject& object : objects) {
      const double d =
          length(Vec3{0, 3, -20} - Sampler(*object.interpolator).pose(timing.time(i)).position);
      EXPECT_LT(scene.znear, d - object.radius) << object.name << ", frame " << i;
      EXPECT_GT(scene.zfar, d + object.radius) << object.name << ", frame " << i;
    }
  }
}

}  // namespace
}  // namespace keyframe
