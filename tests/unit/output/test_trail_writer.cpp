// The trail's sample times and its include.
#include <algorithm>
#include <deque>
#include <string>
#include <vector>

#include "keyframe/base/number_format.hpp"
#include "keyframe/output/trail_writer.hpp"
#include "track_support.hpp"

namespace keyframe {
namespace {

using test::make_track;

// Keys at times no frame at 30 fps falls on (0.31, 1.07), one that one does (2), and a
// last key between two frames (3.01).
const char* const kKeys =
    "0, 0,0,0, 0,1,0, 0\n0.31, 1,0,0, 0,1,0, 0\n1.07, 1,0,1, 0,1,0, 0\n2, 2,1,1, 0,1,0, 0\n"
    "3.01, 3,1,0, 0,1,0, 0\n";

bool contains(const std::vector<double>& times, double t) {
  return std::find(times.begin(), times.end(), t) != times.end();
}

void expect_increasing(const std::vector<double>& times) {
  for (std::size_t i = 1; i < times.size(); ++i) {
    EXPECT_LT(times[i - 1], times[i]) << "at " << i;
  }
}

TEST(TrailTimes, AreEveryFrameAndEveryKeyInOrder) {
  const Track track = make_track(kKeys);
  const FrameTiming timing = *frame_timing(track.start_time(), track.end_time(), 30, 1000);
  const std::vector<double> times = trail_times(track.times(), timing);
  expect_increasing(times);
  for (std::uint64_t i = 0; i < timing.count; ++i)
    EXPECT_TRUE(contains(times, timing.time(i))) << i;
  for (const double t : track.times()) EXPECT_TRUE(contains(times, t)) << t;
  // 91 frames, 3 keys off them (0 s and 2 s are frames 0 and 60): no time twice.
  EXPECT_EQ(times.size(), timing.count + 3);
}

TEST(TrailTimes, KeepTheCapWithEveryKeyAndBothEndFrames) {
  const Track track = make_track(kKeys);
  const FrameTiming timing = *frame_timing(track.start_time(), track.end_time(), 1000, 100000);
  ASSERT_EQ(timing.count, 3011u);
  for (const std::size_t cap : {std::size_t{16}, std::size_t{100}, std::size_t{3000}}) {
    const std::vector<double> times = trail_times(track.times(), timing, cap);
    EXPECT_LE(times.size(), cap);
    EXPECT_GT(times.size(), cap - 6);  // evenly spaced times, not far fewer
    expect_increasing(times);
    for (const double t : track.times()) EXPECT_TRUE(contains(times, t)) << t;
    EXPECT_EQ(times.front(), timing.time(0));
    EXPECT_TRUE(contains(times, timing.time(timing.count - 1)));
    EXPECT_EQ(times.back(), track.end_time());  // the last key, after the last frame
  }
}

TEST(TrailTimes, AMillionFramesGiveTheDefaultCap) {
  const Track track = make_track("0, 0,0,0, 0,1,0, 0\n1000, 1,0,0, 0,1,0, 0\n");
  const FrameTiming timing = *frame_timing(0, 1000, 1000, 2000000);
  ASSERT_EQ(timing.count, 1000001u);
  const std::vector<double> times = trail_times(track.times(), timing);
  // The cap less the two keys' places (they are the end frames' times too).
  EXPECT_LE(times.size(), kTrailMaxPoints);
  EXPECT_GE(times.size(), kTrailMaxPoints - 2);
  expect_increasing(times);
  EXPECT_EQ(times.front(), 0);
  EXPECT_EQ(times.back(), 1000);
}

TEST(TrailTimes, MoreKeysThanTheCapKeepEveryKey) {
  std::string text;
  for (int i = 0; i <= 40; ++i)
    text += std::to_string(i) + ", " + std::to_string(i % 2) + ",0,0, 0,1,0, 0\n";
  const Track track = make_track(text);
  const FrameTiming timing = *frame_timing(0, 40, 30, 100000);
  const std::vector<double> times = trail_times(track.times(), timing, 16);
  for (const double t : track.times()) EXPECT_TRUE(contains(times, t)) << t;
  EXPECT_LE(times.size(), track.size() + 2);
  expect_increasing(times);
}

TEST(TrailTimes, AFrameThatIsAKeyUpToRoundingIsTheKey) {
  // (0.7 - 0.3) * 10 rounds short of 4: the frame at 0.7 is 0.3 + 4 / 10, a rounding
  // away from the key at 0.7. One time, the key's.
  const Track track = make_track("0.3, 0,0,0, 0,1,0, 0\n0.7, 1,0,0, 0,1,0, 0\n");
  const FrameTiming timing = *frame_timing(0.3, 0.7, 10, 1000);
  ASSERT_EQ(timing.count, 5u);
  const std::vector<double> times = trail_times(track.times(), timing);
  EXPECT_EQ(times.size(), 5u);
  EXPECT_EQ(times.back(), 0.7);
}

TEST(TrailTimes, AStillIsOnePoint) {
  const Track track = make_track("2, 1,2,3, 0,1,0, 0\n");
  const FrameTiming timing = *frame_timing(2, 2, 30, 1000);
  EXPECT_EQ(trail_times(track.times(), timing), std::vector<double>{2});
}

TEST(TrailInclude, DeclaresThePointsAtTheKeysExactly) {
  const Track track = make_track("0, 0,0,0, 0,1,0, 0\n0.5, 1,0,0, 0,1,0, 0\n1, 1,2,0, 0,1,0, 0\n");
  const Interpolator interpolator(track, {});
  const FrameTiming timing = *frame_timing(0, 1, 4, 1000);
  const std::string text = trail_include(interpolator, timing);
  EXPECT_NE(text.find("#declare KF_Trail_Count = 5;\n"), std::string::npos) << text;
  EXPECT_NE(text.find("#declare KF_Trail_Points = array[5] {\n  <0, 0, 0>,\n  <0.5, 0, 0>,\n"
                      "  <1, 0, 0>,\n  <1, 1, 0>,\n  <1, 2, 0>\n}\n"),
            std::string::npos)
      << text;
  EXPECT_NE(
      text.find("#declare KF_Trail_Times = array[5] {\n  0,\n  0.25,\n  0.5,\n  0.75,\n  1\n}\n"),
      std::string::npos)
      << text;
  EXPECT_NE(text.find("#declare KF_Trail_Key_Count = 3;\n#declare KF_Trail_Keys = array[3] {\n"
                      "  <0, 0, 0>,\n  <1, 0, 0>,\n  <1, 2, 0>\n}\n"),
            std::string::npos)
      << text;
  EXPECT_NE(text.find("#declare KF_Trail_Key_Times = array[3] {\n  0,\n  0.5,\n  1\n}\n"),
            std::string::npos)
      << text;
}

TEST(TrailInclude, PointsAreWhereTheSamplerPutsTheObject) {
  const Track track = make_track(kKeys);
  InterpolationOptions options;
  options.translation = TranslationMode::catmull_rom;
  const Interpolator interpolator(track, options);
  const FrameTiming timing = *frame_timing(track.start_time(), track.end_time(), 30, 1000);
  Sampler sampler(interpolator);
  const std::string text = trail_include(interpolator, timing);
  // Frame 45's position, as the frame would write it, is among the points.
  std::string expected;
  append_vector(expected, sampler.position(timing.time(45)));
  EXPECT_NE(text.find("  " + expected + ",\n"), std::string::npos) << expected;
}

// A scene of two objects whose trails differ: each named, each its own points and keys.
TEST(SceneTrailInclude, DeclaresEveryObjectsTrailInTheScenesOrder) {
  std::deque<PlannedObject> objects;
  const char* const keys[] = {"0, 0,0,0, 0,1,0, 0\n1, 1,0,0, 0,1,0, 0\n",
                              "0, 0,5,0, 0,1,0, 0\n0.5, 0,6,0, 0,1,0, 0\n1, 0,7,0, 0,1,0, 0\n"};
  for (const char* name : {"glider", "ball"}) {
    PlannedObject& object = objects.emplace_back();
    object.name = name;
    object.track = make_track(keys[objects.size() - 1]);
    object.interpolator.emplace(*object.track, InterpolationOptions{});
  }
  const FrameTiming timing = *frame_timing(0, 1, 2, 1000);
  const std::string text = scene_trail_include(objects, timing);
  // Each declaration whole, one value a line.
  for (const char* declaration :
       {"#declare KF_Trails = 2;\n",
        "#declare KF_Trails_Name = array[2] {\n  \"glider\",\n  \"ball\"\n}\n",
        "#declare KF_Trails_Position = array[2] {\n  KF_glider_Position,\n"
        "  KF_ball_Position\n}\n",
        "#declare KF_Trails_Points = array[2] {\n"
        "  array[3] {\n    <0, 0, 0>,\n    <0.5, 0, 0>,\n    <1, 0, 0>\n  },\n"
        "  array[3] {\n    <0, 5, 0>,\n    <0, 6, 0>,\n    <0, 7, 0>\n  }\n}\n",
        "#declare KF_Trails_Times = array[2] {\n"
        "  array[3] {\n    0,\n    0.5,\n    1\n  },\n"
        "  array[3] {\n    0,\n    0.5,\n    1\n  }\n}\n",
        "#declare KF_Trails_Keys = array[2] {\n"
        "  array[2] {\n    <0, 0, 0>,\n    <1, 0, 0>\n  },\n"
        "  array[3] {\n    <0, 5, 0>,\n    <0, 6, 0>,\n    <0, 7, 0>\n  }\n}\n",
        "#declare KF_Trails_Key_Times = array[2] {\n"
        "  array[2] {\n    0,\n    1\n  },\n"
        "  array[3] {\n    0,\n    0.5,\n    1\n  }\n}\n"}) {
    EXPECT_NE(text.find(declaration), std::string::npos) << declaration << "\nnot in\n" << text;
  }
  // A scene's include names none of a key file's: a template tells the two apart.
  EXPECT_EQ(text.find("KF_Trail_"), std::string::npos) << text;
}

// Many objects share the points one object may have: each gets max_points / objects
// (here 8 evenly spaced times), its keys still among them.
TEST(SceneTrailInclude, TheObjectsShareThePointCap) {
  std::deque<PlannedObject> objects;
  for (const char* name : {"a", "b"}) {
    PlannedObject& object = objects.emplace_back();
    object.name = name;
    object.track = make_track(kKeys);
    object.interpolator.emplace(*object.track, InterpolationOptions{});
  }
  const FrameTiming timing = *frame_timing(0, 3.01, 30, 1000);
  const std::string text = scene_trail_include(objects, timing, 16);
  const std::size_t expected = trail_times(objects[0].track->times(), timing, 8).size();
  EXPECT_LT(expected, 16u);
  const std::string each = "  array[" + std::to_string(expected) + "] {\n";
  const std::size_t first = text.find("#declare KF_Trails_Points = array[2] {\n" + each);
  ASSERT_NE(first, std::string::npos) << text;
  EXPECT_NE(text.find(each, first + 40), std::string::npos) << text;
}

TEST(TrailPath, IsBesideTheFrames) {
  EXPECT_EQ(trail_path("out/fly-by/fly-by_"), "out/fly-by/fly-by_trail.inc");
  EXPECT_EQ(trail_path("f"), "ftrail.inc");
}

}  // namespace
}  // namespace keyframe
