// Numerical hardening: inputs at the edges of double precision and of the formulas'
// guards, every mode over each; then a sweep over every example and over random
// tracks that checks what is written to the scene files themselves.
#include <unistd.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <regex>
#include <sstream>
#include <string>
#include <vector>

#include "keyframe/motion/sampler.hpp"
#include "keyframe/run/run_animation.hpp"
#include "track_support.hpp"

namespace keyframe {
namespace {

using test::near_vec;
using test::Random;
using test::same_rotation;

// A written rotation matrix (10 decimals, each within 5e-11) is orthonormal with
// determinant +1 to within this; the contract.
constexpr double kWrittenMatrixTolerance = 1e-9;

constexpr RotationMode kRotationModes[] = {RotationMode::slerp, RotationMode::bezier,
                                           RotationMode::squad};
constexpr TranslationMode kTranslationModes[] = {
    TranslationMode::linear, TranslationMode::catmull_rom, TranslationMode::centripetal,
    TranslationMode::chordal};

using test::make_track;

Quat about(Vec3 axis, double degrees) { return quat_from_axis_angle(axis, degrees * kPi / 180); }

// The angle of a unit quaternion's rotation, radians in [0, pi]; atan2 keeps tiny
// angles exact where acos(w) would give 0.
double rotation_angle(Quat q) {
  return 2 * std::atan2(std::sqrt(q.x * q.x + q.y * q.y + q.z * q.z), std::fabs(q.w));
}

const char* name(RotationMode mode) {
  return mode == RotationMode::slerp ? "slerp" : mode == RotationMode::bezier ? "bezier" : "squad";
}

TEST(Hardening, OrientationsABillionthOfADegreeApartTurnSmoothly) {
  const double step = 1e-9;  // degrees
  const Track track =
      make_track("0, 0,0,0, 0,1,0, 0\n1, 0,0,0, 0,1,0, 1e-9\n2, 0,0,0, 0,1,0, 2e-9\n");
  for (RotationMode mode : kRotationModes) {
    InterpolationOptions options;
    options.rotation = mode;
    const Interpolator interpolator(track, options);
    Sampler sampler(interpolator);
    for (int i = 0; i <= 20; ++i) {
      const double t = i / 10.0;
      const Quat q = sampler.pose(t).orientation;
      EXPECT_NEAR(length(q), 1.0, 1e-15) << name(mode) << " t " << t;
      // Equal steps about one axis: every mode turns at constant speed. Relative to
      // the angle, for angles of 1e-11 radians.
      const double expected = t * step * kPi / 180;
      EXPECT_NEAR(rotation_angle(q), expected, 1e-6 * step * kPi / 180) << name(mode) << " t " << t;
      if (i > 0) {
        EXPECT_GT(q.y * q.w, 0) << name(mode) << ": turns about +y";
      }
    }
  }
}

TEST(Hardening, ZeroAnd360DegreesAreTheSameOrientation) {
  const std::string text = "0, 0,0,0, 0,1,0, 0\n1, 0,0,0, 0,1,0, 360\n2, 0,0,0, 0,1,0, 0\n";
  const Track track = make_track(text);
  for (RotationMode mode : kRotationModes) {
    InterpolationOptions options;
    options.rotation = mode;
    const Interpolator interpolator(track, options);
    Sampler sampler(interpolator);
    for (int i = 0; i <= 40; ++i) {
      EXPECT_TRUE(same_rotation(sampler.pose(i / 20.0).orientation, Quat{}, 1e-15))
          << name(mode) << ": no motion at t " << i / 20.0;
    }
  }
  // With --spins the same keys are a whole turn there and back.
  const Track spun = make_track(text, {AngleUnit::degrees, true});
  InterpolationOptions options;
  options.spins = true;
  const Interpolator interpolator(spun, options);
  Sampler sampler(interpolator);
  EXPECT_TRUE(same_rotation(sampler.pose(0.25).orientation, about({0, 1, 0}, 90)));
  EXPECT_TRUE(same_rotation(sampler.pose(0.5).orientation, about({0, 1, 0}, 180)));
  EXPECT_TRUE(same_rotation(sampler.pose(1.75).orientation, about({0, 1, 0}, 90)));
}

// Keys exactly 180 degrees apart: either way round is as short, and the rule in
// nearer_sign() (interpolate.hpp) picks the way the angle was written.
TEST(Hardening, HalfTurnsGoTheWayWritten) {
  struct Case {
    const char* keys;
    Quat middle;  // the orientation half-way, at t = 0.5
  };
  const Case cases[] = {
      {"0, 0,0,0, 0,1,0, 0\n1, 0,0,0, 0,1,0, 180\n", about({0, 1, 0}, 90)},
      {"0, 0,0,0, 0,1,0, 0\n1, 0,0,0, 0,1,0, -180\n", about({0, 1, 0}, -90)},
      {"0, 0,0,0, 0,1,0, 180\n1, 0,0,0, 0,1,0, 360\n", about({0, 1, 0}, 270)},
      {"0, 0,0,0, 1,0,0, 90\n1, 0,0,0, 1,0,0, 270\n", about({1, 0, 0}, 180)},
      {"0, 0,0,0, 1,0,0, -45\n1, 0,0,0, 1,0,0, -225\n", about({1, 0, 0}, -135)},
      {"0, 0,0,0, 0,0,0, 0\n1, 0,0,0, 0,0,1, 180\n", about({0, 0, 1}, 90)},
      {"0, 0,0,0, 0,0,0, 0\n1, 0,0,0, 0,0,-2, 180\n", about({0, 0, -1}, 90)},
  };
  for (const Case& c : cases) {
    const Track track = make_track(c.keys);
    for (RotationMode mode : kRotationModes) {
      InterpolationOptions options;
      options.rotation = mode;
      const Interpolator interpolator(track, options);
      Sampler sampler(interpolator);
      EXPECT_TRUE(same_rotation(sampler.pose(0.5).orientation, c.middle, 1e-12))
          << name(mode) << " over\n"
          << c.keys;
    }
  }
}

TEST(Hardening, AChainOfHalfTurnsKeepsTurningOneWay) {
  const Track track = make_track(
      "0, 0,0,0, 0,1,0, 0\n1, 0,0,0, 0,1,0, 180\n2, 0,0,0, 0,1,0, 360\n3, 0,0,0, 0,1,0, 540\n"
      "4, 0,0,0, 0,1,0, 720\n");
  for (RotationMode mode : kRotationModes) {
    InterpolationOptions options;
    options.rotation = mode;
    const Interpolator interpolator(track, options);
    Sampler sampler(interpolator);
    double previous = 0, unwrapped = 0;
    for (int i = 1; i <= 400; ++i) {
      const Quat q = sampler.pose(i / 100.0).orientation;
      const double angle = 2 * std::atan2(q.y, q.w);  // about +y, mod 720 degrees
      double step = angle - previous;
      step -= 4 * kPi * std::round(step / (4 * kPi));
      step -= 2 * kPi * std::round(step / (2 * kPi));  // q and -q: mod 360 degrees
      ASSERT_GT(step, 0) << name(mode) << " turned back at t " << i / 100.0;
      unwrapped += step;
      previous = angle;
    }
    EXPECT_NEAR(unwrapped, 4 * kPi, 1e-9) << name(mode) << ": two whole turns";
  }
}

// Every mode of translation, rotation and speed, as options.
std::vector<InterpolationOptions> every_mode() {
  std::vector<InterpolationOptions> all;
  for (TranslationMode translation : kTranslationModes) {
    for (RotationMode rotation : kRotationModes) {
      for (SpeedMode speed : {SpeedMode::keys, SpeedMode::constant}) {
        InterpolationOptions options;
        options.translation = translation;
        options.rotation = rotation;
        options.speed = speed;
        all.push_back(options);
      }
    }
  }
  return all;
}

bool finite(Vec3 v) { return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z); }

// Samples t - eps, t, t + eps around every key and both ends, and a frame sweep:
// every pose finite with a unit quaternion, and in SpeedMode::keys the keys' poses
// at the keys' times, to within `position_tolerance`.
void expect_sound_everywhere(const Track& track, double position_tolerance) {
  for (const InterpolationOptions& options : every_mode()) {
    const Interpolator interpolator(track, options);
    Sampler sampler(interpolator);
    const double duration = track.end_time() - track.start_time();
    std::vector<double> times;
    for (int i = 0; i <= 300; ++i) times.push_back(track.start_time() + duration * i / 300);
    for (std::size_t k = 0; k < track.size(); ++k) {
      for (double d : {-1e-9, 0.0, 1e-9}) times.push_back(track.time(k) + d);
    }
    for (double t : times) {
      const Pose pose = sampler.pose(t);
      ASSERT_TRUE(finite(pose.position)) << "t " << t;
      ASSERT_NEAR(length(pose.orientation), 1.0, 1e-12) << "t " << t;
    }
    if (options.speed == SpeedMode::constant) continue;
    for (std::size_t k = 0; k < track.size(); ++k) {
      const Pose pose = sampler.pose(track.time(k));
      EXPECT_TRUE(near_vec(pose.position, track.position(k), position_tolerance)) << "key " << k;
      EXPECT_TRUE(same_rotation(pose.orientation, track.orientation(k), 1e-12)) << "key " << k;
    }
  }
}

TEST(Hardening, CoordinatesOfAMillion) {
  const Track track = make_track(
      "0, 1e6,-1e6,1e6, 0,1,0, 0\n1, -1e6,2e6,0, 1,0,0, 90\n2, 1e6,1e6,-3e6, 0,0,1, 30\n"
      "3, 1.5e6,1e6,-3e6, 1,1,0, 60\n");
  expect_sound_everywhere(track, 1e6 * 1e-15 * 8);  // a few ulps of 1e6
}

TEST(Hardening, CoordinatesOfAMillionth) {
  const Track track = make_track(
      "0, 1e-6,-1e-6,1e-6, 0,1,0, 0\n1, -1e-6,2e-6,0, 1,0,0, 90\n2, 1e-6,1e-6,-3e-6, 0,0,1, 30\n"
      "3, 1.5e-6,1e-6,-3e-6, 1,1,0, 60\n");
  expect_sound_everywhere(track, 1e-6 * 1e-15 * 8);
}

TEST(Hardening, KeysAMicrosecondApart) {
  // A pair of keys 1e-6 s apart, at one place and at two.
  expect_sound_everywhere(make_track("0, 0,0,0, 0,1,0, 0\n1, 1,0,0, 0,1,0, 30\n"
                                     "1.000001, 1,0,0, 1,0,0, 60\n2, 2,1,0, 0,1,0, 90\n"),
                          1e-12);
  expect_sound_everywhere(make_track("0, 0,0,0, 0,1,0, 0\n1, 1,0,0, 0,1,0, 30\n"
                                     "1.000001, 1.5,0,0, 0,1,0, 60\n2, 2,1,0, 0,1,0, 90\n"),
                          1e-12);
  // Time steps of 1e-6 throughout.
  std::string text;
  for (int i = 0; i < 20; ++i) {
    text += std::to_string(i * 1e-6) + ", " + std::to_string(i % 3) + ",0," +
            std::to_string(i % 2) + ", 0,1,0, " + std::to_string(i * 10) + "\n";
  }
  expect_sound_everywhere(make_track(text), 1e-12);
}

TEST(Hardening, AMillionKeys) {
  constexpr int kKeys = 1'000'000;
  std::string text;
  text.reserve(kKeys * 48);
  char line[128];
  for (int i = 0; i < kKeys; ++i) {
    std::snprintf(line, sizeof line, "%d, %d,%d,%d, 0,1,%d, %d\n", i, i % 7, i % 5, i % 3, i % 2,
                  (i * 37) % 360);
    text += line;
  }
  Diagnostics diagnostics("million.key");
  const RawKeyframes raw = parse_keyframes(text, diagnostics);
  ASSERT_EQ(raw.keys.size(), static_cast<std::size_t>(kKeys));
  const std::optional<Track> track = build_track(raw, {}, diagnostics);
  ASSERT_TRUE(track);
  for (const auto& [translation, rotation] :
       {std::pair{TranslationMode::linear, RotationMode::slerp},
        std::pair{TranslationMode::catmull_rom, RotationMode::bezier},
        std::pair{TranslationMode::centripetal, RotationMode::squad}}) {
    InterpolationOptions options;
    options.translation = translation;
    options.rotation = rotation;
    const Interpolator interpolator(*track, options);
    Sampler sampler(interpolator);
    for (int k = 0; k < kKeys; k += 99'991) {
      const Pose pose = sampler.pose(k);
      EXPECT_TRUE(near_vec(pose.position, track->position(k), 1e-12)) << "key " << k;
      EXPECT_TRUE(same_rotation(pose.orientation, track->orientation(k), 1e-12)) << "key " << k;
      const Pose between = sampler.pose(k + 0.5);
      ASSERT_TRUE(finite(between.position));
      ASSERT_NEAR(length(between.orientation), 1.0, 1e-12);
    }
  }
}

// --- What is written: every example and random tracks, through the whole pipeline.

class WrittenScenes : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = std::filesystem::temp_directory_path() /
           ("keyframe-hardening-" + std::to_string(::getpid()));
    std::filesystem::remove_all(dir_);
    std::filesystem::create_directories(dir_);
  }
  void TearDown() override { std::filesystem::remove_all(dir_); }

  // Runs the pipeline over `input` into a fresh directory, then checks every frame
  // written; returns how many.
  int run_and_check(const std::string& input, AnimationOptions options) {
    const std::filesystem::path out = dir_ / ("run" + std::to_string(runs_++));
    options.input_path = input;
    options.output_prefix = (out / "f_").string();
    options.template_path = KEYFRAME_SOURCE_DIR "/templates/default.inc";
    options.quiet = true;
    std::ostringstream messages;
    EXPECT_EQ(run_animation(options, messages), kExitSuccess) << input << ": " << messages.str();
    int frames = 0;
    for (const auto& entry : std::filesystem::directory_iterator(out)) {
      if (entry.path().extension() != ".pov") continue;
      check_scene(entry.path());
      ++frames;
    }
    std::filesystem::remove_all(out);
    return frames;
  }

  // Every number finite (no nan, no inf, only plain decimals), and the rotation of
  // KF_Transform orthonormal with determinant +1.
  static void check_scene(const std::filesystem::path& path) {
    std::ifstream in(path);
    std::stringstream buffer;
    buffer << in.rdbuf();
    const std::string text = buffer.str();
    static const std::regex kNotFinite("nan|inf", std::regex::icase);
    ASSERT_FALSE(std::regex_search(text, kNotFinite)) << path;
    const std::string marker = "#declare KF_Transform = transform { matrix <";
    const std::size_t at = text.find(marker);
    ASSERT_NE(at, std::string::npos) << path;
    std::istringstream numbers(text.substr(at + marker.size(), text.find('>', at) - at));
    double m[12];
    for (double& value : m) {
      std::string token;
      std::getline(numbers, token, ',');
      value = std::stod(token);
      ASSERT_TRUE(std::isfinite(value)) << path;
    }
    // Rows 0..2 of POV-Ray's matrix are the images of x, y and z.
    for (int i = 0; i < 3; ++i) {
      for (int j = 0; j < 3; ++j) {
        double product = 0;
        for (int k = 0; k < 3; ++k) product += m[3 * i + k] * m[3 * j + k];
        ASSERT_NEAR(product, i == j ? 1.0 : 0.0, kWrittenMatrixTolerance) << path;
      }
    }
    const double det = m[0] * (m[4] * m[8] - m[5] * m[7]) - m[1] * (m[3] * m[8] - m[5] * m[6]) +
                       m[2] * (m[3] * m[7] - m[4] * m[6]);
    ASSERT_NEAR(det, 1.0, kWrittenMatrixTolerance) << path;
  }

  std::filesystem::path dir_;
  int runs_ = 0;
};

std::vector<AnimationOptions> option_sets() {
  std::vector<AnimationOptions> sets(4);
  sets[1].interpolation.translation = TranslationMode::catmull_rom;
  sets[1].interpolation.rotation = RotationMode::bezier;
  sets[2].interpolation.translation = TranslationMode::centripetal;
  sets[2].interpolation.rotation = RotationMode::squad;
  sets[2].interpolation.speed = SpeedMode::constant;
  sets[3].interpolation.translation = TranslationMode::chordal;
  sets[3].interpolation.rotation = RotationMode::bezier;
  sets[3].interpolation.spins = sets[3].track.spins = true;
  sets[3].ease_spec = "cubic-bezier(0.3, -0.4, 0.6, 1.4)";
  sets[3].camera.mode = CameraMode::fixed;
  return sets;
}

TEST_F(WrittenScenes, EveryExampleInEveryModeIsFiniteAndOrthonormal) {
  int frames = 0, files = 0;
  for (const auto& entry : std::filesystem::directory_iterator(KEYFRAME_SOURCE_DIR "/examples")) {
    if (entry.path().extension() != ".key") continue;
    ++files;
    for (const AnimationOptions& options : option_sets()) {
      frames += run_and_check(entry.path().string(), options);
    }
  }
  EXPECT_GE(files, 6);
  EXPECT_GT(frames, 1000);
}

TEST_F(WrittenScenes, RandomTracksAreFiniteAndOrthonormal) {
  Random random;
  int frames = 0;
  for (int track = 0; track < 40; ++track) {
    const int keys = 2 + static_cast<int>(random.uniform(0, 10));
    const double scale = std::pow(10.0, random.uniform(-6, 6));
    std::string text;
    const double first_time = random.uniform(-10, 10);
    double t = first_time;
    char line[256];
    for (int k = 0; k < keys; ++k) {
      t += std::pow(10.0, random.uniform(-6, 0.5));
      const Vec3 axis = random.uniform(0, 1) < 0.1 ? Vec3{0, 0, 0} : random.unit_vector();
      const double theta =
          axis.x == 0 && axis.y == 0 && axis.z == 0 ? 0 : random.uniform(-1e3, 1e3);
      std::snprintf(line, sizeof line, "%.17g, %.17g,%.17g,%.17g, %.17g,%.17g,%.17g, %.17g\n", t,
                    scale * random.uniform(-1, 1), scale * random.uniform(-1, 1),
                    scale * random.uniform(-1, 1), axis.x, axis.y, axis.z, theta);
      text += line;
    }
    const std::filesystem::path input = dir_ / ("random" + std::to_string(track) + ".key");
    std::ofstream(input) << text;
    for (AnimationOptions options : option_sets()) {
      options.fps = std::fmin(120, 100 / (t - first_time));  // about 100 frames at most
      frames += run_and_check(input.string(), options);
    }
  }
  EXPECT_GT(frames, 1000);
}

}  // namespace
}  // namespace keyframe
