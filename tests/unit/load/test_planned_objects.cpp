// Load of a scene file (load/planned_objects.cpp): every object's files, read relative
// to the scene file's folder, each checked with its own name, and the plan's objects.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include "keyframe/load/planned_animation.hpp"
#include "keyframe/motion/sampler.hpp"
#include "temp_folder.hpp"

namespace keyframe {
namespace {

class SceneLoad : public test::TempFolderTest {
 protected:
  void SetUp() override {
    TempFolderTest::SetUp();
    options_.template_path = KEYFRAME_SOURCE_DIR "/templates/default.inc";
    std::filesystem::create_directories(dir_ / "scene");
    file("scene/a.key", "0, 0,0,0, 0,1,0, 0\n2, 4,0,0, 0,1,0, 90\n");
    file("scene/b.key", "# late and early\n1, 0,2,0, 0,1,0, 0\n1.5, 1,2,0, 0,1,0, 0\n");
    file("scene/ball.inc", "#declare KF_Object = sphere { 0, KF_Object_Radius }\n");
  }
  std::string file(const char* name, const std::string& text) const {
    const std::string path = (dir_ / name).string();
    std::ofstream(path) << text;
    return path;
  }
  std::unique_ptr<const PlannedAnimation> load(const std::string& scene) {
    options_.input_path = file("scene/scene.txt", scene);
    return load_animation(options_, messages_);
  }
  std::string in_scene(const char* name) const { return (dir_ / "scene" / name).string(); }
  AnimationOptions options_;
  std::ostringstream messages_;
};

TEST_F(SceneLoad, ReadsEveryObjectsFilesRelativeToTheSceneFile) {
  const auto plan = load("object a a.key\nobject b b.key radius 0.5 pov ball.inc weight 2\n");
  ASSERT_TRUE(plan) << messages_.str();
  EXPECT_TRUE(plan->scene.named_objects);
  ASSERT_EQ(plan->objects.size(), 2u);
  const PlannedObject& a = plan->objects[0];
  const PlannedObject& b = plan->objects[1];
  EXPECT_EQ(a.name, "a");
  EXPECT_EQ(a.radius, options_.camera.object_radius);
  EXPECT_EQ(a.weight, 1);
  EXPECT_TRUE(a.pov_include.empty());
  EXPECT_EQ(b.name, "b");
  EXPECT_EQ(b.radius, 0.5);
  EXPECT_EQ(b.weight, 2);
  EXPECT_EQ(b.pov_include, "ball.inc");
  EXPECT_EQ(b.pov_path, in_scene("ball.inc"));
  EXPECT_EQ(b.source_name, in_scene("b.key"));
  // The clip is the union of the objects' keys: 0 to 2 s.
  EXPECT_EQ(plan->timing.start, 0);
  EXPECT_EQ(plan->timing.count, 61u);
  std::string inputs;
  for (const RunFile& input : plan->inputs) inputs += input.what + " " + input.path + "\n";
  EXPECT_EQ(inputs, "the scene file " + options_.input_path + "\nthe keyframe file of object a " +
                        in_scene("a.key") + "\nthe keyframe file of object b " + in_scene("b.key") +
                        "\nthe pov include of object b " + in_scene("ball.inc") +
                        "\nthe template " + options_.template_path + "\n");
  // b starts late and ends early: held, and warned of once, at its line.
  EXPECT_EQ(messages_.str(), options_.input_path +
                                 ":2:1: warning: object b holds its first key's pose from the "
                                 "clip's start, t = 0 s, to its first key at 1 s, and its last "
                                 "key's pose from 1.5 s to the clip's end at 2 s (the clip runs "
                                 "from the earliest first key to the latest last)\n");
  EXPECT_EQ(Sampler(*b.interpolator).position(0).y, 2);
}

TEST_F(SceneLoad, ReportsEveryMissingFileAtItsPlaceAndEveryKeyFilesErrors) {
  file("scene/bad.key", "0, 0,0,0, 0,1,0, 0\n1, 1,0,x, 0,1,0, 0\n");
  file("scene/plain.inc", "// no object here\n");
  const auto plan =
      load("object a missing.key\nobject b bad.key pov plain.inc\nobject c a.key pov gone.inc\n");
  EXPECT_FALSE(plan);
  const std::string out = messages_.str();
  for (const std::string& expected :
       {options_.input_path + ":1:10: error: cannot open '" + in_scene("missing.key"),
        in_scene("bad.key") + ":2:8: error: expected a number for z",
        options_.input_path + ":2:22: error: 'plain.inc' declares no KF_Object",
        options_.input_path + ":3:20: error: cannot open '" + in_scene("gone.inc")}) {
    EXPECT_NE(out.find(expected), std::string::npos) << expected << "\nin\n" << out;
  }
}

// The scene file's own errors and those of the files its good lines name, at once.
TEST_F(SceneLoad, ReportsTheFilesOfGoodLinesBesideTheBadLines) {
  EXPECT_FALSE(load("object a a.key raduis 2\nobject b missing.key\n"));
  const std::string out = messages_.str();
  EXPECT_NE(out.find(":1:16: error: expected one of"), std::string::npos) << out;
  EXPECT_NE(out.find(":2:10: error: cannot open '" + in_scene("missing.key")), std::string::npos)
      << out;
}

TEST_F(SceneLoad, FramesTheNamedObjectAloneForChaseAndTrackByName) {
  options_.camera.mode = CameraMode::chase;
  options_.camera_object = "b";
  const auto plan = load("object a a.key\nobject b b.key radius 0.5\n");
  ASSERT_TRUE(plan) << messages_.str();
  const std::vector<TargetMember>& members = plan->target->members();
  ASSERT_EQ(members.size(), 2u);
  EXPECT_EQ(members[0].weight, 0);
  EXPECT_EQ(members[1].weight, 1);
  options_.camera_object = "nobody";
  EXPECT_THROW(load("object a a.key\n"), UsageError);
}

// `translation` and `rotation` over the options' for one object: its curves are those
// of its key file run alone with those options.
TEST_F(SceneLoad, AnObjectsOwnModesAreThoseOfItsKeyFileAloneWithThem) {
  file("scene/c.key",
       "0, 0,0,0, 0,1,0, 0\n1, 4,0,0, 0,1,0, 90\n2, 4,4,0, 1,0,0, 90\n3, 0,4,4, 0,0,1, 45\n");
  const auto scene =
      load("object a c.key translation Catmull-Rom rotation squad\nobject b c.key\n");
  ASSERT_TRUE(scene) << messages_.str();
  options_.input_path = in_scene("c.key");
  const auto plain = load_animation(options_, messages_);
  options_.interpolation.translation = TranslationMode::catmull_rom;
  options_.interpolation.rotation = RotationMode::squad;
  const auto own = load_animation(options_, messages_);
  ASSERT_TRUE(plain && own) << messages_.str();
  Sampler a(*scene->objects[0].interpolator), b(*scene->objects[1].interpolator);
  Sampler alone_plain(*plain->objects[0].interpolator), alone_own(*own->objects[0].interpolator);
  for (double t = 0; t <= 3; t += 0.125) {
    const Pose pa = a.pose(t), pb = b.pose(t), po = alone_own.pose(t), pp = alone_plain.pose(t);
    EXPECT_EQ(pa.position.x, po.position.x) << t;
    EXPECT_EQ(pa.position.y, po.position.y) << t;
    EXPECT_EQ(pa.orientation.w, po.orientation.w) << t;
    EXPECT_EQ(pb.position.x, pp.position.x) << t;
    EXPECT_EQ(pb.orientation.w, pp.orientation.w) << t;
  }
  messages_.str("");
  EXPECT_FALSE(load("object a c.key translation spline\n"));
  EXPECT_NE(messages_.str().find(":1:28: error: expected a translation mode (linear, catmull-rom, "
                                 "centripetal, chordal, as --translation takes), found 'spline'"),
            std::string::npos)
      << messages_.str();
}

TEST_F(SceneLoad, TwoIncludesOfOneFileNameFromTwoFoldersAreRefused) {
  std::filesystem::create_directories(dir_ / "scene/other");
  file("scene/other/ball.inc", "#declare KF_Object = sphere { 0, 1 }\n");
  EXPECT_FALSE(load("object a a.key pov ball.inc\nobject b b.key pov other/ball.inc\n"));
  EXPECT_NE(messages_.str().find(":2:20: error: 'ball.inc' is also the file name of object a's "
                                 "pov include"),
            std::string::npos)
      << messages_.str();
}

}  // namespace
}  // namespace keyframe
