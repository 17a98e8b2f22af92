// Which options go together (cli/option_rules.hpp): each rule refuses what it names
// and nothing else, in the order the header lists.
#include <gtest/gtest.h>

#include <string>

#include "keyframe/cli/option_rules.hpp"

namespace keyframe {
namespace {

AnimationOptions frames() {
  AnimationOptions options;
  options.input_path = "a.key";
  options.output_prefix = "out/a_";
  return options;
}

TEST(OptionRules, TheDefaultsGoTogether) { EXPECT_EQ(option_rule_violation(frames(), {}), ""); }

TEST(OptionRules, CameraOptionsOnlyWhereTheModeUsesThem) {
  AnimationOptions options = frames();
  GivenOptions given;
  given.framing = true;
  EXPECT_EQ(option_rule_violation(options, given), "");
  options.camera.mode = CameraMode::fixed;
  EXPECT_EQ(option_rule_violation(options, given),
            "--framing applies to every --camera mode but fixed, which shows the whole path");

  given = {};
  given.camera_direction = true;
  given.camera_word = "Chase";
  options.camera.mode = CameraMode::chase;
  EXPECT_EQ(option_rule_violation(options, given),
            "--camera-direction applies to --camera frame, track and fixed, not Chase");
  for (CameraMode mode : {CameraMode::frame, CameraMode::track, CameraMode::fixed}) {
    options.camera.mode = mode;
    EXPECT_EQ(option_rule_violation(options, given), "");
  }

  given = {};
  given.camera_smooth = true;
  given.camera_word = "track";
  options.camera.mode = CameraMode::track;
  EXPECT_EQ(option_rule_violation(options, given),
            "--camera-smooth applies to --camera frame and chase, not track");
  options.camera.mode = CameraMode::chase;
  EXPECT_EQ(option_rule_violation(options, given), "");
}

TEST(OptionRules, TimeTangentsNeedACurveWithTangents) {
  AnimationOptions options = frames();
  options.interpolation.tangents = TangentMode::time;
  GivenOptions given;
  given.tangents = true;
  EXPECT_NE(option_rule_violation(options, given).find("--tangents time shapes a smooth curve"),
            std::string::npos);
  options.interpolation.rotation = RotationMode::bezier;
  EXPECT_EQ(option_rule_violation(options, given), "");
  options.interpolation.rotation = RotationMode::slerp;
  options.interpolation.translation = TranslationMode::centripetal;
  EXPECT_EQ(option_rule_violation(options, given), "");
  // The default, not chosen: no rule applies.
  options.interpolation.translation = TranslationMode::linear;
  given.tangents = false;
  EXPECT_EQ(option_rule_violation(options, given), "");
}

TEST(OptionRules, TheShutterBelongsToTheBlurAndTheBlurToTheFrames) {
  AnimationOptions options = frames();
  GivenOptions given;
  given.shutter = true;
  EXPECT_EQ(option_rule_violation(options, given),
            "--shutter is the motion blur's: give --motion-blur N (2 to " +
                std::to_string(kMaxSubframes) + ") too");
  options.blur.subframes = 4;
  EXPECT_EQ(option_rule_violation(options, given), "");
  options.output_prefix.clear();
  options.gltf_path = "a.glb";
  given.gltf = true;
  EXPECT_NE(option_rule_violation(options, given).find("--motion-blur writes sub-frame scenes"),
            std::string::npos);
  options.check = true;
  EXPECT_EQ(option_rule_violation(options, given), "");
}

TEST(OptionRules, OneTableToStandardOutput) {
  AnimationOptions options = frames();
  options.poses_path = "-";
  EXPECT_EQ(option_rule_violation(options, {}), "");
  options.keys_path = "-";
  EXPECT_EQ(option_rule_violation(options, {}),
            "--poses and --keys cannot both write to standard output");
}

TEST(OptionRules, GltfOptionsNeedTheAsset) {
  AnimationOptions options = frames();
  GivenOptions given;
  given.gltf_bake = true;
  EXPECT_EQ(option_rule_violation(options, given),
            "--gltf-bake shapes the --gltf asset: give --gltf FILE.glb too");
  given.gltf_mesh = true;
  EXPECT_EQ(option_rule_violation(options, given),
            "--gltf-mesh shapes the --gltf asset or the viewer's object: give --gltf FILE.glb "
            "too, or leave out the outputs to watch it");
  given.gltf = true;
  EXPECT_EQ(option_rule_violation(options, given), "");
}

TEST(OptionRules, NoOutputsIsTheViewer) {
  AnimationOptions options = frames();
  options.output_prefix.clear();
  ASSERT_TRUE(options.shows_viewer());
  EXPECT_EQ(option_rule_violation(options, {}), "");
  options.trail = true;  // the viewer draws it
  EXPECT_EQ(option_rule_violation(options, {}), "");
  GivenOptions given;
  given.gltf_mesh = true;  // the viewer's object
  EXPECT_EQ(option_rule_violation(options, given), "");
  options.poses_path = "p.csv";
  EXPECT_FALSE(options.shows_viewer());
  EXPECT_EQ(option_rule_violation(options, {}),
            "--poses and --keys go with the frames or the asset: give OUTPREFIX or --gltf too");
  options.poses_path.clear();
  options.gltf_path = "a.glb";
  EXPECT_EQ(option_rule_violation(options, {}),
            "--trail draws the path in the frames: give OUTPREFIX");
  options.check = true;
  EXPECT_EQ(option_rule_violation(options, {}), "");
}

TEST(OptionRules, ScreenshotOptionsAreTheViewers) {
  AnimationOptions options = frames();
  GivenOptions given;
  given.screenshot = true;
  EXPECT_EQ(option_rule_violation(options, given),
            "--screenshot is the viewer's: leave out OUTPREFIX, --gltf, --poses, --keys and "
            "--check");
  given = {};
  given.at_frame = true;
  EXPECT_EQ(option_rule_violation(options, given),
            "--at-frame is the viewer's: leave out OUTPREFIX, --gltf, --poses, --keys and --check");
  options.output_prefix.clear();
  EXPECT_EQ(option_rule_violation(options, given), "");
  given.at = true;
  EXPECT_EQ(option_rule_violation(options, given), "give --at or --at-frame, not both");
  given = {};
  given.background = true;
  EXPECT_EQ(option_rule_violation(options, given),
            "--background is the --screenshot's: give --screenshot FILE.png too");
  given.screenshot = true;
  EXPECT_EQ(option_rule_violation(options, given), "");
  options.blur.subframes = 4;
  EXPECT_EQ(option_rule_violation(options, given),
            "--motion-blur writes sub-frame scenes beside the frames: give OUTPREFIX (the viewer "
            "shows each moment sharp)");
}

// The first rule broken is the one reported: a misplaced camera option before the
// tables' clash, and that before tables with nothing to go beside.
TEST(OptionRules, TheFirstRuleBrokenIsReported) {
  AnimationOptions options = frames();
  options.output_prefix.clear();
  options.poses_path = options.keys_path = "-";
  options.camera.mode = CameraMode::fixed;
  GivenOptions given;
  given.framing = true;
  EXPECT_EQ(option_rule_violation(options, given).substr(0, 9), "--framing");
  given.framing = false;
  EXPECT_EQ(option_rule_violation(options, given).substr(0, 7), "--poses");
  options.keys_path.clear();
  EXPECT_EQ(option_rule_violation(options, given).substr(0, 24), "--poses and --keys go wi");
}

}  // namespace
}  // namespace keyframe
