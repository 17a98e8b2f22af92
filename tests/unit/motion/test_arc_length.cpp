// Arc length and constant speed: lengths against dense polylines, and the speed
// between frames of the examples.
#include <fstream>
#include <sstream>
#include <string>

#include "keyframe/motion/arc_length.hpp"
#include "keyframe/motion/sampler.hpp"
#include "track_support.hpp"

namespace keyframe {
namespace {

Track track_from(const std::string& text) {
  Diagnostics diagnostics("test");
  auto track = build_track(parse_keyframes(text, diagnostics), {}, diagnostics);
  EXPECT_TRUE(track.has_value());
  return *track;
}

Track example(const char* name) {
  std::ifstream in(std::string(KEYFRAME_SOURCE_DIR) + "/examples/" + name);
  std::stringstream s;
  s << in.rdbuf();
  return track_from(s.str());
}

double polyline_length(const TranslationCurve& curve, int steps_per_segment) {
  double sum = 0;
  for (std::size_t i = 0; i < curve.segment_count(); ++i) {
    Vec3 previous = curve.position(i, 0);
    for (int k = 1; k <= steps_per_segment; ++k) {
      const Vec3 p = curve.position(i, static_cast<double>(k) / steps_per_segment);
      sum += length(p - previous);
      previous = p;
    }
  }
  return sum;
}

TEST(ArcLength, OfStraightSegmentsIsTheirLength) {
  const Track track = track_from("0, 0,0,0, 0,1,0,0\n1, 3,4,0, 0,1,0,0\n2, 3,4,12, 0,1,0,0\n");
  const TranslationCurve curve(track, TranslationMode::linear);
  const ArcLength arc(curve);
  EXPECT_NEAR(arc.total(), 17, 1e-12);
  std::size_t cursor = 0;
  EXPECT_TRUE(test::near_vec(arc.position(2.5, cursor), {1.5, 2, 0}, 1e-12));
  EXPECT_TRUE(test::near_vec(arc.position(11, cursor), {3, 4, 6}, 1e-12));
  // Beyond the ends the motion goes on along the end direction.
  EXPECT_TRUE(test::near_vec(arc.position(18, cursor), {3, 4, 13}, 1e-12));
  EXPECT_TRUE(test::near_vec(arc.position(-5, cursor), {-3, -4, 0}, 1e-12));
}

TEST(ArcLength, OfCurvesMatchesADensePolyline) {
  const Track track = example("zigzag.key");
  for (TranslationMode mode :
       {TranslationMode::catmull_rom, TranslationMode::centripetal, TranslationMode::chordal}) {
    const TranslationCurve curve(track, mode);
    const ArcLength arc(curve);
    const double dense = polyline_length(curve, 200000);
    EXPECT_NEAR(arc.total(), dense, 1e-8 * dense) << "mode " << static_cast<int>(mode);
  }
}

TEST(ArcLength, LocateInvertsTheLength) {
  const Track track = example("fly-by.key");
  const TranslationCurve curve(track, TranslationMode::catmull_rom);
  const ArcLength arc(curve);
  std::size_t cursor = 0;
  for (double fraction : {0.0, 0.1, 0.33, 0.5, 0.77, 1.0}) {
    const ArcLength::Place place = arc.locate(fraction * arc.total(), cursor);
    // Length up to the place, by a dense polyline over the segments before it.
    double length_to = 0;
    for (std::size_t i = 0; i < place.segment; ++i) {
      Vec3 prev = curve.position(i, 0);
      for (int k = 1; k <= 100000; ++k) {
        const Vec3 p = curve.position(i, k / 100000.0);
        length_to += length(p - prev);
        prev = p;
      }
    }
    Vec3 prev = curve.position(place.segment, 0);
    for (int k = 1; k <= 100000; ++k) {
      const Vec3 p = curve.position(place.segment, place.u * k / 100000.0);
      length_to += length(p - prev);
      prev = p;
    }
    EXPECT_NEAR(length_to, fraction * arc.total(), 1e-7) << "fraction " << fraction;
  }
}

// The speed between consecutive frames at 30 fps, relative to the mean: < 0.5 %.
double worst_speed_variation(const Track& track, TranslationMode mode, double fps) {
  InterpolationOptions options;
  options.translation = mode;
  options.speed = SpeedMode::constant;
  const Interpolator interpolator(track, options);
  Sampler sampler(interpolator);
  const FrameTiming timing = *frame_timing(track.start_time(), track.end_time(), fps, 100000);
  std::vector<double> steps;
  Vec3 previous = sampler.pose(timing.time(0)).position;
  for (std::uint64_t i = 1; i < timing.count; ++i) {
    const Vec3 p = sampler.pose(timing.time(i)).position;
    steps.push_back(length(p - previous));
    previous = p;
  }
  double mean = 0;
  for (double s : steps) mean += s;
  mean /= static_cast<double>(steps.size());
  double worst = 0;
  for (double s : steps) worst = std::fmax(worst, std::fabs(s - mean) / mean);
  return worst;
}

TEST(ConstantSpeed, VariesByLessThanHalfAPercentBetweenFrames) {
  for (const char* name : {"fly-by.key", "zigzag.key", "tumble.key"}) {
    const Track track = example(name);
    // Splines only: across a corner of a linear path, the straight line between two
    // frames is shorter than the path travelled (LocateInvertsTheLength covers that).
    for (TranslationMode mode :
         {TranslationMode::catmull_rom, TranslationMode::centripetal, TranslationMode::chordal}) {
      const double worst = worst_speed_variation(track, mode, 30);
      EXPECT_LT(worst, 0.005) << name << " mode " << static_cast<int>(mode);
      std::printf("%-10s mode %d: speed between frames varies by %.4f %%\n", name,
                  static_cast<int>(mode), 100 * worst);
    }
  }
}

TEST(ConstantSpeed, WithAWholeAnimationEaseTheEaseIsTheDistanceCurve) {
  const Track track = example("zigzag.key");
  InterpolationOptions options;
  options.translation = TranslationMode::catmull_rom;
  options.speed = SpeedMode::constant;
  std::string error;
  options.ease = make_ease(*parse_ease_spec("ease-in-out", error));
  options.ease_scope = EaseScope::whole;
  const Interpolator interpolator(track, options);
  Sampler sampler(interpolator);
  const ArcLength& arc = *interpolator.arc_length();
  std::size_t cursor = 0;
  for (double fraction : {0.0, 0.1, 0.5, 0.9, 1.0}) {
    const double t = track.start_time() + fraction * (track.end_time() - track.start_time());
    const Vec3 expected = arc.position(arc.total() * options.ease(fraction), cursor);
    EXPECT_TRUE(test::near_vec(sampler.pose(t).position, expected, 1e-12)) << fraction;
  }
}

}  // namespace
}  // namespace keyframe
