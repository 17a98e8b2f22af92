// The viewer's animation of a scene file (view/viewed_animation.hpp): every object's
// pose is its own Sampler's, each object has its own trail and keys, and a reload
// watches every file the scene names.
#include <gtest/gtest.h>

#include <algorithm>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "keyframe/gltf/glider_mesh.hpp"
#include "keyframe/load/planned_animation.hpp"
#include "keyframe/view/viewed_animation.hpp"
#include "temp_folder.hpp"

namespace keyframe::view {
namespace {

class ViewedScene : public test::TempFolderTest {
 protected:
  std::string file(const char* name, const std::string& text) {
    std::ofstream(path(name)) << text;
    return path(name);
  }
  std::unique_ptr<ViewedAnimation> load(const std::string& scene) {
    options_.template_path = KEYFRAME_SOURCE_DIR "/templates/default.inc";
    options_.input_path = file("scene.txt", scene);
    options_.fps = 10;
    options_.quiet = true;
    std::ostringstream messages;
    auto plan = load_animation(options_, messages);
    EXPECT_TRUE(plan) << messages.str();
    if (!plan) return nullptr;
    std::vector<ObjectShape> shapes;
    for (const PlannedObject& object : plan->objects) {
      shapes.push_back({glider_mesh(object.radius), !object.pov_include.empty()});
    }
    return std::make_unique<ViewedAnimation>(std::move(plan), std::move(shapes));
  }
  AnimationOptions options_;
};

void expect_same(const Pose& a, const Pose& b, const std::string& where) {
  EXPECT_EQ(a.position.x, b.position.x) << where;
  EXPECT_EQ(a.position.y, b.position.y) << where;
  EXPECT_EQ(a.position.z, b.position.z) << where;
  EXPECT_EQ(a.orientation.w, b.orientation.w) << where;
  EXPECT_EQ(a.orientation.x, b.orientation.x) << where;
  EXPECT_EQ(a.orientation.y, b.orientation.y) << where;
  EXPECT_EQ(a.orientation.z, b.orientation.z) << where;
}

// Three objects of their own keys and times: one over the whole clip, one that starts
// late and one that ends early (both hold their end poses outside their keys).
constexpr const char* kScene =
    "object whole whole.key\n"
    "object late late.key radius 0.5\n"
    "object early early.key weight 2\n";

class ThreeObjects : public ViewedScene {
 protected:
  void SetUp() override {
    ViewedScene::SetUp();
    file("whole.key", "0, 0,0,0, 0,1,0, 0\n1, 2,1,0, 0,1,0, 40\n3, 4,0,2, 1,0,0, 90\n");
    file("late.key", "1.2, 0,3,0, 0,1,0, 0\n2, 1,3,1, 0,0,1, 30\n2.9, 3,2,1, 0,1,0, 10\n");
    file("early.key", "0, -2,0,0, 0,1,0, 0\n0.5, -2,1,0, 0,1,0, 60\n1.7, -1,1,-1, 0,1,0, 90\n");
    animation_ = load(kScene);
    ASSERT_TRUE(animation_);
  }
  std::unique_ptr<ViewedAnimation> animation_;
};

TEST_F(ThreeObjects, EveryObjectsPoseIsItsOwnSamplers) {
  ViewedAnimation& a = *animation_;
  const PlannedAnimation& plan = a.plan();
  ASSERT_EQ(a.object_count(), 3u);
  std::vector<Sampler> samplers;
  for (const PlannedObject& object : plan.objects) samplers.emplace_back(*object.interpolator);
  // Every frame, a time between frames, and both sides of every key, in an order that
  // goes back and forth (the samplers' fast path is forwards).
  std::vector<double> times;
  for (std::uint64_t i = 0; i < a.timing().count; ++i) {
    times.push_back(a.timing().time(i));
    times.push_back(a.timing().time(i) + 0.37 / a.timing().fps);
  }
  for (double k : a.key_times()) times.insert(times.end(), {k - 1e-9, k, k + 1e-9});
  std::reverse(times.begin() + static_cast<std::ptrdiff_t>(times.size() / 2), times.end());
  for (double t : times) {
    const std::vector<Pose> poses = a.poses(t);
    ASSERT_EQ(poses.size(), 3u);
    for (std::size_t i = 0; i < 3; ++i) {
      const std::string where = plan.objects[i].name + " at " + std::to_string(t) + " s";
      const Pose expected = samplers[i].pose(t);
      expect_same(poses[i], expected, where);
      expect_same(a.pose(i, t), expected, where);
      const MotionRates rates = samplers[i].rates(t);
      EXPECT_EQ(a.rates(i, t).speed, rates.speed) << where;
    }
  }
  // The objects are not all in one place: a pose of the first object for all of them
  // would fail above.
  const std::vector<Pose> middle = a.poses(1.5);
  EXPECT_GT(length(middle[0].position - middle[1].position), 1);
  EXPECT_GT(length(middle[1].position - middle[2].position), 1);
}

TEST_F(ThreeObjects, EachObjectHasItsOwnKeysAndTrail) {
  ViewedAnimation& a = *animation_;
  const PlannedAnimation& plan = a.plan();
  std::vector<double> every;
  std::size_t count = 0;
  for (std::size_t i = 0; i < a.object_count(); ++i) {
    const Track& track = *plan.objects[i].track;
    EXPECT_EQ(a.object_key_count(i), track.size());
    count += track.size();
    every.insert(every.end(), track.times().begin(), track.times().end());
    ASSERT_EQ(a.key_positions(i).size(), track.size());
    for (std::size_t k = 0; k < track.size(); ++k) {
      EXPECT_EQ(a.key_positions(i)[k].x, track.position(k).x) << plan.objects[i].name;
      EXPECT_EQ(a.key_positions(i)[k].z, track.position(k).z) << plan.objects[i].name;
    }
    // The trail runs through the object's own positions at its own trail times.
    Sampler sampler(*plan.objects[i].interpolator);
    ASSERT_EQ(a.trail_points(i).size(), a.trail_times(i).size());
    ASSERT_FALSE(a.trail_points(i).empty());
    for (std::size_t p = 0; p < a.trail_points(i).size(); ++p) {
      const Vec3 expected = sampler.position(a.trail_times(i)[p]);
      EXPECT_EQ(a.trail_points(i)[p].x, expected.x) << plan.objects[i].name << " point " << p;
      EXPECT_EQ(a.trail_points(i)[p].y, expected.y) << plan.objects[i].name << " point " << p;
    }
  }
  EXPECT_EQ(a.key_count(), count);
  std::sort(every.begin(), every.end());
  every.erase(std::unique(every.begin(), every.end()), every.end());
  EXPECT_EQ(a.key_times(), every);
  // 0 is in two files, and listed once.
  EXPECT_EQ(every.size(), count - 1);
  // The segments are each object's: at 2.5 s the late object is between its keys 1 and
  // 2, the early one past its last key (its last segment), the whole one in segment 1.
  EXPECT_EQ(a.segment(0, 2.5), 1u);
  EXPECT_EQ(a.segment(1, 2.5), 1u);
  EXPECT_EQ(a.segment(2, 2.5), 1u);
  EXPECT_EQ(a.segment(1, 1.5), 0u);
  EXPECT_EQ(a.segment(2, 0.2), 0u);
}

// A reload watches the scene file and every file it names (key files, `pov` includes,
// meshes), with the template: a save of any of them reloads.
TEST_F(ViewedScene, ReloadsWatchEveryFileTheSceneNames) {
  const std::string a = file("a.key", "0, 0,0,0, 0,1,0, 0\n2, 4,0,0, 0,1,0, 0\n");
  const std::string b = file("b.key", "0, 0,2,0, 0,1,0, 0\n2, 4,2,0, 0,1,0, 0\n");
  const std::string c = file("c.key", "0, 0,4,0, 0,1,0, 0\n2, 4,4,0, 0,1,0, 0\n");
  const std::string include = file("ball.inc", "#declare KF_Object = sphere { 0, 1 }\n");
  // A model with a mesh in its scene, its accessor without data (all zeros).
  const std::string mesh = file("mesh.gltf", R"({"asset": {"version": "2.0"},
 "accessors": [{"componentType": 5126, "count": 3, "type": "VEC3"}],
 "meshes": [{"primitives": [{"attributes": {"POSITION": 0}}]}],
 "nodes": [{"mesh": 0}], "scenes": [{"nodes": [0]}]})");
  auto animation =
      load("object a a.key\nobject b b.key pov ball.inc\nobject c c.key mesh mesh.gltf\n");
  ASSERT_TRUE(animation);
  std::vector<std::string> watched = animation->watched_files();
  std::vector<std::string> expected{options_.input_path,   a, b, include, c, mesh,
                                    options_.template_path};
  std::sort(watched.begin(), watched.end());
  std::sort(expected.begin(), expected.end());
  EXPECT_EQ(watched, expected);
}

}  // namespace
}  // namespace keyframe::view
