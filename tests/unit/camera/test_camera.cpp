// The camera stage: every mode aims where its definition says, frames the object at
// its size, and keeps it in view; expectations computed here, not by the camera code.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include "keyframe/camera/camera.hpp"
#include "keyframe/input/camera_keys.hpp"
#include "track_support.hpp"

namespace keyframe {
namespace {

using test::near_vec;
using test::track_from;

// Shares of the image height.
constexpr double kShareTolerance = 1e-9;

double angle_between(Vec3 a, Vec3 b) { return std::atan2(length(cross(a, b)), dot(a, b)); }

// The nominal lens, written out: a vertical field of view of 40 degrees, and POV-Ray's
// horizontal `angle` for it at width / height = aspect.
double nominal_horizontal_degrees(double aspect) {
  return 2 * std::atan(std::tan(degrees_to_radians(20)) * aspect) * 180 / kPi;
}

struct CameraRun {
  std::vector<double> times;
  std::vector<Vec3> objects;
  std::vector<CameraView> views;
};

CameraRun run_camera(const std::string& keys, const CameraSettings& settings, double fps = 30,
                     const CameraPath* keyed = nullptr) {
  const Track track = track_from(keys);
  const Interpolator interpolator(track, {});
  const FrameTiming timing = *frame_timing(track.start_time(), track.end_time(), fps, 100000);
  const CameraTarget target = CameraTarget::single(interpolator, settings.object_radius);
  const PathBounds bounds = sample_path_bounds(target, timing);
  CameraPlanner planner(target, timing, settings, bounds, keyed);
  Sampler sampler(interpolator);
  CameraRun run;
  for (std::uint64_t i = 0; i < timing.count; ++i) {
    const double t = timing.time(i);
    run.times.push_back(t);
    run.objects.push_back(sampler.position(t));
    run.views.push_back(planner.view(t, {run.objects.back()}));
    // The box of camera locations holds every frame's.
    const Vec3 c = run.views.back().location;
    EXPECT_TRUE(c.x >= planner.location_min().x && c.y >= planner.location_min().y &&
                c.z >= planner.location_min().z && c.x <= planner.location_max().x &&
                c.y <= planner.location_max().y && c.z <= planner.location_max().z);
  }
  return run;
}

const char* const kFlyBy =
    "0.0, -2.5,0,1.5, 0,1,0,0\n1.5, -0.8,0.8,0, 1,0,0,35\n3.0, 1.2,1.2,0, 0,1,0,90\n"
    "4.0, 2.5,0.7,1.5, 0,1,0,180\n";

// A path of hundreds of units, fast for a radius-1 object.
const char* const kFarPath =
    "0, 0,0,0, 0,1,0,0\n1.5, 150,20,100, 0,1,0,0\n3, 300,0,-50, 0,1,0,0\n4.5, 200,60,-250, "
    "0,1,0,0\n"
    "6, 400,10,-300, 0,1,0,0\n";

TEST(Camera, EveryTrackingModeAimsAtTheObjectAndFramesIt) {
  for (CameraMode mode : {CameraMode::frame, CameraMode::chase, CameraMode::track}) {
    for (const char* keys : {kFlyBy, kFarPath}) {
      for (double framing : {0.1, 0.4, 0.9}) {
        CameraSettings settings;
        settings.mode = mode;
        settings.framing = framing;
        const CameraRun run = run_camera(keys, settings);
        const double aspect = 640.0 / 480.0;
        for (std::size_t i = 0; i < run.views.size(); ++i) {
          const CameraView& v = run.views[i];
          EXPECT_TRUE(near_vec(v.look_at, run.objects[i], 0));
          // POV-Ray's vertical half angle from its horizontal `angle` and `right`.
          const double tan_half_vertical =
              std::tan(degrees_to_radians(v.angle_degrees) / 2) / aspect;
          const double distance = length(run.objects[i] - v.location);
          EXPECT_NEAR(test::projected_height_share(1, distance, tan_half_vertical), framing,
                      kShareTolerance)
              << "mode " << static_cast<int>(mode) << " frame " << i;
        }
      }
    }
  }
}

TEST(Camera, TallImagesFrameTheObjectByTheirWidth) {
  CameraSettings settings;
  settings.width = 300;
  settings.height = 900;
  settings.framing = 0.6;
  const CameraRun run = run_camera(kFlyBy, settings);
  const CameraView& v = run.views[40];
  // The sphere's width share: the horizontal half angle is POV-Ray's angle / 2.
  const double distance = length(run.objects[40] - v.location);
  EXPECT_NEAR(
      test::projected_height_share(1, distance, std::tan(degrees_to_radians(v.angle_degrees) / 2)),
      0.6, kShareTolerance);
}

// The rigid frame camera stands where the nominal lens frames the object, for wide
// and tall images: its lens is the nominal one.
TEST(Camera, TheRigidFrameCameraUsesTheNominalLens) {
  for (const auto& [width, height] : {std::pair{640, 480}, std::pair{120, 160}}) {
    CameraSettings settings;
    settings.width = width;
    settings.height = height;
    settings.smooth_seconds = 0;
    const CameraRun run = run_camera(kFlyBy, settings);
    for (const CameraView& v : run.views) {
      EXPECT_NEAR(v.angle_degrees, nominal_horizontal_degrees(double(width) / height), 1e-9)
          << width << "x" << height;
    }
  }
}

TEST(Camera, FrameTravelsWithTheObjectFromItsDirection) {
  CameraSettings settings;
  settings.direction = {0, 1, -1};
  const CameraRun run = run_camera(kFlyBy, settings);
  for (std::size_t i = 0; i < run.views.size(); ++i) {
    const Vec3 from_object = run.views[i].location - run.objects[i];
    // Within the reach of the steady direction (camera_follow.hpp)
    EXPECT_LT(angle_between(from_object, settings.direction), std::asin(kFollowReach) * 1.05) << i;
  }
  // and exactly on it at the first and last frame.
  EXPECT_LT(angle_between(run.views.front().location - run.objects.front(), settings.direction),
            1e-9);
  EXPECT_LT(angle_between(run.views.back().location - run.objects.back(), settings.direction),
            1e-9);
}

// A smoothing shorter than a frame is the smoothing of one frame (camera.cpp): the same
// views, bit for bit, so that planning a few frames far apart never pays for a grid of
// sigma / 8 over the whole clip.
TEST(Camera, TheFrameCameraSmoothsOverAtLeastOneFrame) {
  CameraSettings shorter, one_frame;
  const double fps = 2;
  shorter.smooth_seconds = 0.01;
  one_frame.smooth_seconds = 1 / fps;
  const CameraRun a = run_camera(kFlyBy, shorter, fps), b = run_camera(kFlyBy, one_frame, fps);
  ASSERT_EQ(a.views.size(), b.views.size());
  for (std::size_t i = 0; i < a.views.size(); ++i) {
    EXPECT_EQ(a.views[i].location.x, b.views[i].location.x) << i;
    EXPECT_EQ(a.views[i].location.y, b.views[i].location.y) << i;
    EXPECT_EQ(a.views[i].location.z, b.views[i].location.z) << i;
  }
  // and longer than a frame it is as asked: not the one-frame smoothing.
  CameraSettings longer;
  longer.smooth_seconds = 2 / fps;
  const CameraRun c = run_camera(kFlyBy, longer, fps);
  double largest = 0;
  for (std::size_t i = 0; i < b.views.size(); ++i) {
    largest = std::max(largest, length(c.views[i].location - b.views[i].location));
  }
  EXPECT_GT(largest, 1e-3);
}

TEST(Camera, TrackStandsStillAndFixedLooksAtThePathCentre) {
  CameraSettings settings;
  settings.mode = CameraMode::track;
  const CameraRun track = run_camera(kFlyBy, settings);
  settings.mode = CameraMode::fixed;
  const CameraRun fixed = run_camera(kFlyBy, settings);
  // The path's centre, from its bounding box: x in [-2.5, 2.5], y in [0, 1.2], z in [0, 1.5].
  const Vec3 centre{0, 0.6, 0.75};
  for (std::size_t i = 0; i < fixed.views.size(); ++i) {
    EXPECT_TRUE(near_vec(track.views[i].location, track.views[0].location, 0));
    EXPECT_TRUE(near_vec(fixed.views[i].location, track.views[0].location, 0));
    EXPECT_TRUE(near_vec(fixed.views[i].look_at, centre, 1e-12));
    EXPECT_NEAR(fixed.views[i].angle_degrees, nominal_horizontal_degrees(640.0 / 480.0), 1e-9);
  }
}

// fixed: the whole path in view. The largest angle from the view axis at which any
// part of the object is seen stays inside the cone inscribed in the image, whose half
// angle is the smaller of the two half fields of view (computed here from 40 degrees).
TEST(Camera, FixedKeepsTheWholePathInViewForRandomPaths) {
  test::Random random;
  for (int n = 0; n < 30; ++n) {
    std::string keys;
    const double scale = std::pow(10.0, random.uniform(-3, 4));
    for (int k = 0; k < 12; ++k) {
      char line[200];
      std::snprintf(line, sizeof line, "%d, %.17g,%.17g,%.17g, 0,1,0,0\n", k,
                    scale * random.uniform(-1, 1), scale * random.uniform(-1, 1),
                    scale * random.uniform(-1, 1));
      keys += line;
    }
    CameraSettings settings;
    settings.mode = CameraMode::fixed;
    settings.object_radius = random.uniform(0.01, 3) * scale;
    settings.width = n % 2 ? 640 : 300;  // wide and tall images
    settings.height = n % 2 ? 480 : 900;
    const double aspect = static_cast<double>(settings.width) / settings.height;
    const double half_vertical = degrees_to_radians(20);
    const double half_horizontal = std::atan(std::tan(half_vertical) * aspect);
    const double limit = std::min(half_vertical, half_horizontal);
    const CameraRun run = run_camera(keys, settings, 4);
    // It stands 1.15 (R_path + r) / sin(limit) from the path's centre, along its direction.
    const Track track = track_from(keys);
    const Interpolator interpolator(track, {});
    const PathBounds bounds = sample_path_bounds(
        interpolator, *frame_timing(track.start_time(), track.end_time(), 4, 1000));
    const Vec3 d = settings.direction * (1 / length(settings.direction));
    EXPECT_TRUE(near_vec(
        run.views[0].location,
        bounds.center + d * (1.15 * (bounds.radius + settings.object_radius) / std::sin(limit)),
        1e-9 * scale));
    for (std::size_t i = 0; i < run.views.size(); ++i) {
      const Vec3 to_object = run.objects[i] - run.views[i].location;
      const double extent = angle_between(run.views[i].look_at - run.views[i].location, to_object) +
                            std::asin(settings.object_radius / length(to_object));
      EXPECT_LT(extent, limit) << "path " << n << " frame " << i;
    }
  }
}

TEST(Camera, ViewsTurnSlowlyAndTheSkyNeverFlips) {
  for (CameraMode mode : {CameraMode::frame, CameraMode::chase, CameraMode::track}) {
    for (const char* keys : {kFlyBy, kFarPath}) {
      CameraSettings settings;
      settings.mode = mode;
      const CameraRun run = run_camera(keys, settings);
      for (std::size_t i = 1; i < run.views.size(); ++i) {
        const CameraView &a = run.views[i - 1], &b = run.views[i];
        EXPECT_LT(angle_between(a.look_at - a.location, b.look_at - b.location),
                  degrees_to_radians(mode == CameraMode::track ? 10 : 3))
            << static_cast<int>(mode) << " frame " << i;
        EXPECT_TRUE(near_vec(b.sky, {0, 1, 0}, 0));
      }
    }
  }
}

TEST(Camera, AKeyedCameraIsAtItsKeysAndLooksAtTheObject) {
  Diagnostics diagnostics("cam.txt");
  const RawKeyframes raw = parse_camera_keys("0, 0,2,-8\n2, 6,3,-6\n4, 0,1,8\n", diagnostics);
  const auto path = build_camera_path(raw, TranslationMode::catmull_rom, diagnostics);
  ASSERT_TRUE(path.has_value());
  CameraSettings settings;
  settings.mode = CameraMode::path;
  const CameraRun run = run_camera(kFlyBy, settings, 30, &*path);
  EXPECT_TRUE(near_vec(run.views[0].location, {0, 2, -8}, 1e-12));
  EXPECT_TRUE(near_vec(run.views[60].location, {6, 3, -6}, 1e-12));
  EXPECT_TRUE(near_vec(run.views[120].location, {0, 1, 8}, 1e-12));
  for (std::size_t i = 0; i < run.views.size(); ++i) {
    EXPECT_TRUE(near_vec(run.views[i].look_at, run.objects[i], 0));
  }
}

TEST(Camera, AKeyedCameraThatComesIntoTheObjectStopsTheRun) {
  Diagnostics diagnostics("cam.txt");
  // The object passes (0, 1, 0.75) near t = 1.75; the camera goes through it.
  const RawKeyframes raw = parse_camera_keys("0, -4,1,0.75\n4, 4,1,0.75\n", diagnostics);
  const auto path = build_camera_path(raw, TranslationMode::linear, diagnostics);
  ASSERT_TRUE(path.has_value());
  CameraSettings settings;
  settings.mode = CameraMode::path;
  try {
    run_camera(kFlyBy, settings, 30, &*path);
    FAIL() << "no error";
  } catch (const CameraError& e) {
    EXPECT_NE(std::string(e.what()).find("the camera comes too close to the object at t = "),
              std::string::npos)
        << e.what();
  }
}

TEST(Camera, AStillGetsACameraOutsideTheObjectInEveryMode) {
  for (CameraMode mode :
       {CameraMode::frame, CameraMode::chase, CameraMode::track, CameraMode::fixed}) {
    CameraSettings settings;
    settings.mode = mode;
    const CameraRun run = run_camera("0, 1,2,3, 0,1,0,20\n", settings);
    ASSERT_EQ(run.views.size(), 1u);
    EXPECT_GT(length(run.views[0].location - Vec3{1, 2, 3}), 2 * settings.object_radius);
  }
}

// A 0.056 s clip under an overshooting whole-clip ease, framed close and blurred (found
// by make fuzz): the smoothing's grid is the clip's two ends, where s = p, so the grid
// bounds saw no offset at all, while between the frames the object runs out along the
// segment and back. The sub-frames are views too: at every one the frame camera stays
// about half its distance from its rigid place or nearer, outside the object and
// framing it; and the frames' views are those of the same clip without a blur.
TEST(Camera, TheFrameCameraStaysClearAtEverySubframe) {
  const Track track = track_from("1.1, -3,0.6,12, 0,0,1,20\n1.156, 2,0.1,0, 0,1,0,-20\n");
  InterpolationOptions options;
  options.ease_scope = EaseScope::whole;
  options.ease = Ease::cubic_bezier(0.3, -0.4, 0.6, 1.4);
  const Interpolator interpolator(track, options);
  const FrameTiming timing = *frame_timing(track.start_time(), track.end_time(), 30, 100);
  ASSERT_EQ(timing.count, 2u);
  CameraSettings settings;
  settings.framing = 0.95;
  const MotionBlur blur{3, 0.5};
  const CameraTarget target = CameraTarget::single(interpolator, settings.object_radius);
  const PathBounds bounds = sample_path_bounds(target, timing);
  CameraPlanner planner(target, timing, settings, bounds, nullptr, blur);
  CameraPlanner unblurred(target, timing, settings, bounds, nullptr);
  CameraPlanner frames = planner;
  // D, the rigid camera's distance: the nominal lens frames the sphere at 0.95 of the
  // height (r / sqrt(d^2 - r^2) = 0.95 tan(20 degrees)).
  const double rigid = std::sqrt(1 + 1 / std::pow(0.95 * std::tan(degrees_to_radians(20)), 2));
  Sampler sampler(interpolator);
  double nearest = INFINITY;
  for (std::uint64_t i = 0; i < timing.count; ++i) {
    const double t = timing.time(i);
    const Vec3 object = sampler.position(t);
    const CameraView with = frames.view(t, {object}), without = unblurred.view(t, {object});
    EXPECT_EQ(with.location.x, without.location.x);
    EXPECT_EQ(with.location.y, without.location.y);
    EXPECT_EQ(with.location.z, without.location.z);
    EXPECT_EQ(with.angle_degrees, without.angle_degrees);
  }
  for (std::uint64_t i = 0; i < timing.count; ++i) {
    for (int k = 0; k < blur.subframes; ++k) {
      const double t = subframe_time(timing, i, blur, k);
      const Vec3 object = sampler.position(t);
      const CameraView view = planner.view(t, {object});  // the internal error it was
      nearest = std::min(nearest, length(view.location - object));
      EXPECT_NEAR(std::tan(std::asin(1 / length(view.location - object))) /
                      (std::tan(degrees_to_radians(view.angle_degrees) / 2) / settings.aspect()),
                  0.95, kShareTolerance);
    }
  }
  std::printf("the frame camera at the sub-frames: at least %.3f of its distance from the object\n",
              nearest / rigid);
  EXPECT_GE(nearest, 0.5 * rigid);
}

// A camera that stands still (track, fixed) cannot step aside: an object that passes
// where it stands between two frames (at a sub-frame) stops the run, naming the options.
TEST(Camera, AStandingCameraTheObjectPassesThroughStopsTheRun) {
  const Track track =
      track_from("0, 0,0,0, 0,1,0,0\n0.5, 1.3303,0.8869,-2.9563, 0,1,0,0\n1, 0,0,0, 0,1,0,0\n");
  const Interpolator interpolator(track, {});
  const FrameTiming timing = *frame_timing(0, 1, 1, 100);
  for (CameraMode mode : {CameraMode::track, CameraMode::fixed}) {
    CameraSettings settings;
    settings.mode = mode;
    const CameraTarget target = CameraTarget::single(interpolator, settings.object_radius);
    const PathBounds bounds = sample_path_bounds(target, timing);
    EXPECT_NO_THROW(CameraPlanner(target, timing, settings, bounds, nullptr));
    try {
      CameraPlanner(target, timing, settings, bounds, nullptr, MotionBlur{4, 1});
      FAIL() << "no error";
    } catch (const CameraError& e) {
      EXPECT_NE(std::string(e.what()).find("(frame 0, sub-frame 3)"), std::string::npos)
          << e.what();
      EXPECT_NE(std::string(e.what()).find("a higher --fps, a shorter --shutter"),
                std::string::npos)
          << e.what();
    }
  }
}

TEST(Camera, BoundsUseTheFarthestSampledPoint) {
  const Track track = track_from("0, -1,0,0, 0,1,0,0\n1, 1,0,0, 0,1,0,0\n2, 0,0.5,0, 0,1,0,0\n");
  const Interpolator interpolator(track, {});
  const PathBounds b = sample_path_bounds(interpolator, *frame_timing(0, 2, 1, 10));
  EXPECT_TRUE(near_vec(b.center, {0, 0.25, 0}, 0));
  EXPECT_DOUBLE_EQ(b.radius, std::sqrt(1 + 0.0625));
  EXPECT_DOUBLE_EQ(b.largest_step, 2);  // from (-1, 0, 0) to (1, 0, 0)
}

}  // namespace
}  // namespace keyframe
