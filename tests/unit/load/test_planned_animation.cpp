// Load (load/planned_animation.hpp): from files and options to a planned animation,
// with nothing written, as every writer and any other consumer receives it.
#include <fcntl.h>
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include "keyframe/input/gltf_mesh.hpp"
#include "keyframe/load/planned_animation.hpp"
#include "temp_folder.hpp"

namespace keyframe {
namespace {

namespace fs = std::filesystem;

class Load : public test::TempFolderTest {
 protected:
  void SetUp() override {
    TempFolderTest::SetUp();
    options_.template_path = KEYFRAME_SOURCE_DIR "/templates/default.inc";
  }
  std::string file(const char* name, const std::string& text) const {
    const std::string path = (dir_ / name).string();
    std::ofstream(path) << text;
    return path;
  }
  // "WHAT PATH" a line, in the plan's order.
  static std::string inputs_of(const PlannedAnimation& plan) {
    std::string lines;
    for (const RunFile& input : plan.inputs) lines += input.what + " " + input.path + "\n";
    return lines;
  }
  AnimationOptions options_;
  std::ostringstream messages_;
};

TEST_F(Load, PlansEveryFrameAndWritesNothing) {
  options_.input_path = file("a.key", "0, 0,0,0, 0,1,0, 0\n2.5, 4,1,0, 0,1,0, 90\n");
  options_.output_prefix = (dir_ / "out/a_").string();
  const auto plan = load_animation(options_, messages_);
  ASSERT_TRUE(plan) << messages_.str();
  EXPECT_EQ(plan->source_name, options_.input_path);
  EXPECT_EQ(plan->objects.front().track->size(), 2u);
  EXPECT_EQ(plan->timing.count, 76u);  // 2.5 s at 30 fps, both ends
  EXPECT_EQ(plan->timing.time(75), 2.5);
  EXPECT_EQ(plan->scene.template_include, "default.inc");
  EXPECT_EQ(plan->scene.frame_count, 76u);
  EXPECT_EQ(plan->scene.trail_include, "");  // the writers' to set
  EXPECT_NE(plan->template_text.find("KF_Object"), std::string::npos);
  // The plan's own camera gives the views the frames will have.
  CameraPlanner camera = *plan->camera;
  const Vec3 end = Sampler(*plan->objects.front().interpolator).pose(2.5).position;
  const CameraView view = camera.view(2.5, {end});
  EXPECT_GT(length(view.location - end), options_.camera.object_radius);
  EXPECT_EQ(messages_.str(), "");
  EXPECT_EQ(files_in_dir(), 1u);  // a.key alone: no out/
}

TEST_F(Load, ReportsTheInputsErrorsAndPlansNothing) {
  options_.input_path = file("bad.key", "0, 0,0,0, 0,1,0, 0\n-1, 1,0,0, 0,1,0, 0\n");
  EXPECT_FALSE(load_animation(options_, messages_));
  EXPECT_NE(messages_.str().find("bad.key:2:"), std::string::npos) << messages_.str();
}

TEST_F(Load, ReadsTheEaseTableAndTheCameraPath) {
  options_.input_path = file("a.key", "0, 0,0,0, 0,1,0, 0\n4, 8,0,0, 0,1,0, 0\n");
  options_.ease_spec = "table:" + file("ease.txt", "0 0\n0.5 0.8\n1 1\n");
  options_.camera.mode = CameraMode::path;
  options_.camera_path = file("camera.txt", "0, 0,3,-10\n4, 8,3,-10\n");
  const auto plan = load_animation(options_, messages_);
  ASSERT_TRUE(plan) << messages_.str();
  ASSERT_TRUE(plan->keyed_camera);
  EXPECT_EQ(plan->keyed_camera->keys().size(), 2u);
  // The table's 0.5 -> 0.8 at the middle of the one segment: x = 8 * 0.8.
  EXPECT_NEAR(Sampler(*plan->objects.front().interpolator).pose(2).position.x, 6.4, 1e-12);
}

// The plan lists every file it read, in the order read, as the options name them: the
// runner checks its outputs against them and the viewer watches them.
TEST_F(Load, ListsEveryFileItRead) {
  options_.input_path = file("a.key", "0, 0,0,0, 0,1,0, 0\n4, 8,0,0, 0,1,0, 0\n");
  const auto keys_and_template = load_animation(options_, messages_);
  ASSERT_TRUE(keys_and_template) << messages_.str();
  EXPECT_EQ(inputs_of(*keys_and_template), "the keyframe file " + options_.input_path +
                                               "\nthe template " + options_.template_path + "\n");
  EXPECT_FALSE(keys_and_template->objects.front().mesh);

  const std::string ease_table = file("ease.txt", "0 0\n0.5 0.8\n1 1\n");
  options_.ease_spec = "table:" + ease_table;
  options_.camera.mode = CameraMode::path;
  options_.camera_path = file("camera.txt", "0, 0,3,-10\n4, 8,3,-10\n");
  // A model with a mesh in its scene, its accessor without data (all zeros).
  options_.gltf_mesh_path = file("mesh.gltf", R"({"asset": {"version": "2.0"},
 "accessors": [{"componentType": 5126, "count": 3, "type": "VEC3"}],
 "meshes": [{"primitives": [{"attributes": {"POSITION": 0}}]}],
 "nodes": [{"mesh": 0}], "scenes": [{"nodes": [0]}]})");
  const auto every_input = load_animation(options_, messages_);
  ASSERT_TRUE(every_input) << messages_.str();
  EXPECT_EQ(inputs_of(*every_input), "the --ease table " + ease_table + "\n" +
                                         "the keyframe file " + options_.input_path + "\n" +
                                         "the template " + options_.template_path + "\n" +
                                         "the camera path file " + options_.camera_path + "\n" +
                                         "the --gltf-mesh model " + options_.gltf_mesh_path + "\n");
  ASSERT_TRUE(every_input->objects.front().mesh);
  EXPECT_EQ(every_input->objects.front().mesh->model.meshes.size(), 1u);
}

// Standard input is listed as "-", as the options name it.
TEST_F(Load, ListsStandardInputAsGiven) {
  options_.input_path = "-";
  const int keys =
      ::open(file("a.key", "0, 0,0,0, 0,1,0, 0\n1, 1,0,0, 0,1,0, 0\n").c_str(), O_RDONLY);
  ASSERT_GE(keys, 0);
  const int saved = ::dup(STDIN_FILENO);
  ::dup2(keys, STDIN_FILENO);
  const auto plan = load_animation(options_, messages_);
  ::dup2(saved, STDIN_FILENO);
  ::close(saved);
  ::close(keys);
  ASSERT_TRUE(plan) << messages_.str();
  EXPECT_EQ(plan->source_name, "<stdin>");
  EXPECT_EQ(plan->inputs.at(0).path, "-");
}

// A --gltf-mesh is read and checked with the other inputs, its errors named by the
// option, as for every input not tied to a line.
TEST_F(Load, RefusesAMeshThatIsNoModelNamingTheOption) {
  options_.input_path = file("a.key", "0, 0,0,0, 0,1,0, 0\n1, 1,0,0, 0,1,0, 0\n");
  options_.gltf_mesh_path = file("mesh.glb", "glTF but not really");
  try {
    load_animation(options_, messages_);
    ADD_FAILURE() << "no error";
  } catch (const RunError& e) {
    EXPECT_EQ(std::string(e.what()).find("--gltf-mesh: '" + options_.gltf_mesh_path +
                                         "' is not a valid glTF asset: "),
              0u)
        << e.what();
  }
}

TEST_F(Load, RefusesATemplateWithoutTheObject) {
  options_.input_path = file("a.key", "0, 0,0,0, 0,1,0, 0\n1, 1,0,0, 0,1,0, 0\n");
  options_.template_path = file("empty.inc", "// nothing\n");
  EXPECT_THROW(load_animation(options_, messages_), RunError);
}

TEST_F(Load, RefusesABadEaseAsAUsageError) {
  options_.input_path = file("a.key", "0, 0,0,0, 0,1,0, 0\n1, 1,0,0, 0,1,0, 0\n");
  options_.ease_spec = "eas-in";
  EXPECT_THROW(load_animation(options_, messages_), UsageError);
}

}  // namespace
}  // namespace keyframe
