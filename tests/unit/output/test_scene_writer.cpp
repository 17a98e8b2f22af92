// The POV-Ray matrix layout, and what every scene declares.
#include <regex>
#include <stdexcept>

#include "keyframe/output/scene_writer.hpp"
#include "test_support.hpp"

namespace keyframe {
namespace {

using test::kUnitTolerance;

// POV-Ray's matrix takes row vectors: the first three triples are the images of x, y, z.
TEST(PovMatrix, TriplesAreTheImagesOfTheBasisVectors) {
  Pose pose;
  pose.orientation = quat_from_axis_angle({0, 1, 0}, kPi / 2);  // x -> -z, z -> x
  pose.position = {1, 2, 3};
  const PovMatrix m = pov_matrix(pose);
  const double expected[12] = {0, 0, -1, 0, 1, 0, 1, 0, 0, 1, 2, 3};
  for (int i = 0; i < 12; ++i) EXPECT_NEAR(m.v[i], expected[i], kUnitTolerance) << "entry " << i;
}

TEST(PovMatrix, RowVectorProductMatchesTheRotation) {
  test::Random random;
  for (int n = 0; n < 100; ++n) {
    Pose pose;
    pose.orientation = random.rotation();
    const PovMatrix m = pov_matrix(pose);
    const Vec3 v{random.uniform(-1, 1), random.uniform(-1, 1), random.uniform(-1, 1)};
    // POV-Ray: v' = v.x * row0 + v.y * row1 + v.z * row2 + row3
    const Vec3 pov{v.x * m.v[0] + v.y * m.v[3] + v.z * m.v[6],
                   v.x * m.v[1] + v.y * m.v[4] + v.z * m.v[7],
                   v.x * m.v[2] + v.y * m.v[5] + v.z * m.v[8]};
    EXPECT_TRUE(test::near_vec(pov, rotate(pose.orientation, v), 16 * kUnitTolerance));
  }
}

TEST(WriteScene, DeclaresEveryNameOnceAndPlacesTheObject) {
  SceneSettings settings;
  settings.template_include = "default.inc";
  settings.frame_count = 10;
  settings.aspect = 4.0 / 3.0;
  settings.camera_min = {-1, 2, -10};
  settings.camera_max = {1, 2, -9};
  FrameState frame;
  frame.camera.location = {0, 2, -10};
  frame.camera.look_at = {1, 0, 2};
  frame.camera.sky = {0, 1, 0};
  frame.camera.angle_degrees = 50.25;
  frame.index = 3;
  frame.time = 0.1;
  frame.poses = {Pose{{1, -0.0, 2}, {}}};
  std::string scene;
  write_scene(scene, settings, {}, frame);
  for (const char* name :
       {"KF_Frame", "KF_Frame_Count", "KF_Time", "KF_Position", "KF_Orientation", "KF_Transform",
        "KF_Camera_Location", "KF_Camera_Look_At", "KF_Camera_Sky", "KF_Camera_Angle",
        "KF_Camera_Min", "KF_Camera_Max", "KF_Object_Radius", "KF_Path_Min", "KF_Path_Max",
        "KF_Path_Center", "KF_Path_Radius", "KF_Path_Step"}) {
    const std::regex declare(std::string("#declare ") + name + " = ");
    const auto n = std::distance(std::sregex_iterator(scene.begin(), scene.end(), declare),
                                 std::sregex_iterator());
    EXPECT_EQ(n, 1) << name;
  }
  EXPECT_NE(scene.find("#version 3.7;"), std::string::npos);
  EXPECT_NE(scene.find("#declare KF_Frame = 3;"), std::string::npos);
  EXPECT_NE(scene.find("#declare KF_Frame_Count = 10;"), std::string::npos);
  EXPECT_NE(scene.find("#declare KF_Time = 0.1;"), std::string::npos);
  EXPECT_NE(scene.find("#declare KF_Position = <1, 0, 2>;"), std::string::npos);
  EXPECT_NE(scene.find("#declare KF_Orientation = <1, 0, 0, 0>;"), std::string::npos);
  EXPECT_NE(scene.find("#include \"default.inc\""), std::string::npos);
  EXPECT_NE(scene.find("look_at KF_Camera_Look_At"), std::string::npos);
  // The frame's own camera, and the lens by name, so a template can read it.
  EXPECT_NE(scene.find("#declare KF_Camera_Location = <0, 2, -10>;"), std::string::npos);
  EXPECT_NE(scene.find("#declare KF_Camera_Look_At = <1, 0, 2>;"), std::string::npos);
  EXPECT_NE(scene.find("#declare KF_Camera_Angle = 50.25;"), std::string::npos);
  EXPECT_NE(scene.find("#declare KF_Camera_Max = <1, 2, -9>;"), std::string::npos);
  EXPECT_NE(scene.find("  angle KF_Camera_Angle\n"), std::string::npos);
  EXPECT_NE(scene.find("right x * 1.3333333333"), std::string::npos);
  EXPECT_NE(scene.find("object { KF_Object transform { KF_Transform } }"), std::string::npos);
  EXPECT_EQ(scene.find("-0,"), std::string::npos);
  EXPECT_EQ(scene.find("nan"), std::string::npos);
}

TEST(WriteScene, SubframesSayWhichAndFramesSayTheyAreBlurred) {
  SceneSettings settings;
  settings.template_include = "t.inc";
  FrameState frame;
  frame.poses.resize(1);
  frame.index = 7;
  frame.time = 0.25;
  std::string unblurred, blurred, subframe;
  write_scene(unblurred, settings, {}, frame);
  settings.blur = {8, 0.5};
  write_scene(blurred, settings, {}, frame);
  // The frame's own scene: one line more, the rest as without blur.
  const std::string line =
      "// Motion blur: its image is the mean of sub-frames _s00 .. _s07 (shutter 0.5 of the "
      "frame interval), in linear light.\n";
  const std::size_t second = unblurred.find('\n') + 1;
  EXPECT_EQ(blurred, unblurred.substr(0, second) + line + unblurred.substr(second));
  EXPECT_EQ(blurred.find("KF_Subframe"), std::string::npos);

  frame.subframe = 3;
  frame.time = 0.2421875;
  write_scene(subframe, settings, {}, frame);
  EXPECT_EQ(subframe.rfind("// Frame 7, sub-frame 3 of 8 (motion blur), of an animation", 0), 0u);
  EXPECT_NE(subframe.find("#declare KF_Frame = 7;\n"), std::string::npos);
  // Sub-frame 3 of 8's offset (subframe_offset.hpp), right after the count.
  EXPECT_NE(subframe.find("#declare KF_Subframe = 3;\n#declare KF_Subframes = 8;\n"
                          "#declare KF_Subframe_Offset = <0.4375, 0.1875>;\n"),
            std::string::npos);
  EXPECT_NE(subframe.find("#declare KF_Time = 0.2421875;\n"), std::string::npos);
  EXPECT_EQ(subframe.find("// Motion blur"), std::string::npos);
}

// A sub-frame's camera is the look_at camera written out, its direction shifted by the
// offset (render.subframe-offset renders it against the look_at camera); a frame's own
// is the look_at camera, with or without blur.
TEST(WriteScene, SubframesShiftTheirCameraByTheirOffset) {
  SceneSettings settings;
  settings.template_include = "t.inc";
  settings.aspect = 16.0 / 9.0;
  settings.blur = {4, 0.5};
  FrameState frame;
  frame.poses.resize(1);
  std::string blurred, subframe;
  write_scene(blurred, settings, {}, frame);
  EXPECT_NE(blurred.find("  right x * 1.7777777778\n  angle KF_Camera_Angle\n"
                         "  look_at KF_Camera_Look_At\n}\n"),
            std::string::npos);
  EXPECT_EQ(blurred.find("KF_Camera_Forward"), std::string::npos);

  frame.subframe = 1;
  write_scene(subframe, settings, {}, frame);
  const std::string camera =
      "#declare KF_Camera_Forward = vnormalize(KF_Camera_Look_At - KF_Camera_Location);\n"
      "#declare KF_Camera_Right = vnormalize(vcross(KF_Camera_Sky, KF_Camera_Forward)) * "
      "1.7777777778;\n"
      "#declare KF_Camera_Up = vnormalize(vcross(KF_Camera_Forward, KF_Camera_Right));\n"
      "camera {\n"
      "  perspective\n"
      "  location KF_Camera_Location\n"
      "  right KF_Camera_Right\n"
      "  up KF_Camera_Up\n"
      "  direction KF_Camera_Forward * 1.7777777778 / (2 * tan(radians(KF_Camera_Angle) / 2))\n"
      "    + KF_Subframe_Offset.x / image_width * KF_Camera_Right + KF_Subframe_Offset.y / "
      "image_height * KF_Camera_Up\n"
      "}\n\n"
      "object { KF_Object transform { KF_Transform } }\n";
  ASSERT_GE(subframe.size(), camera.size());
  EXPECT_EQ(subframe.substr(subframe.size() - camera.size()), camera);
  EXPECT_EQ(subframe.find("look_at KF_Camera_Look_At"), std::string::npos);
  EXPECT_EQ(subframe.find("camera {"), subframe.rfind("camera {"));  // one camera
}

TEST(WriteScene, ReplacesTheBuffer) {
  SceneSettings settings;
  settings.template_include = "t.inc";
  std::string scene = "old contents";
  FrameState frame;
  frame.poses.resize(1);
  write_scene(scene, settings, {}, frame);
  EXPECT_EQ(scene.find("old contents"), std::string::npos);
}

}  // namespace
}  // namespace keyframe
