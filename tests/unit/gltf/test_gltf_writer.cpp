// The asset file: written, read back with tinygltf (write -> parse), and its errors.
#include <gtest/gtest.h>
#include <tiny_gltf.h>
#include <unistd.h>

#include <deque>
#include <filesystem>
#include <fstream>
#include <functional>
#include <memory>
#include <nlohmann/json.hpp>
#include <regex>
#include <set>
#include <sstream>

#include "keyframe/gltf/gltf_writer.hpp"
#include "keyframe/input/gltf_mesh.hpp"
#include "temp_folder.hpp"
#include "test_support.hpp"

namespace keyframe {
namespace {

namespace fs = std::filesystem;

// One object, named "object", shown by `mesh` (none: the glider) at `radius`: a key
// file alone's.
std::deque<PlannedObject> shown_by(const GltfMesh* mesh, double radius) {
  std::deque<PlannedObject> objects;
  PlannedObject& object = objects.emplace_back();
  object.name = "object";
  object.radius = radius;
  // The test's own model, which outlives the asset's writer.
  if (mesh) object.mesh = std::shared_ptr<const GltfMesh>(mesh, [](const GltfMesh*) {});
  return objects;
}

class GltfWriter : public test::TempFolderTest {
 protected:
  // Two keys, a second apart, and a camera standing still: every channel two keys.
  static GltfAnimation animation(bool zoom) {
    GltfAnimation a;
    const auto channel = [](int width, std::vector<float> values) {
      GltfChannel c;
      c.exact = true;
      c.width = width;
      c.times = {0, 1};
      c.values = std::move(values);
      return c;
    };
    a.objects.emplace_back();
    a.objects[0].name = "object";
    a.objects[0].translation = channel(3, {1, 2, -3, 4, 5, -6});
    a.objects[0].rotation = channel(4, {0, 0, 0, 1, 0, 0.6f, 0, 0.8f});
    a.camera_translation = channel(3, {0, 1, 10, 0, 1, 12});
    a.camera_rotation = channel(4, {0, 0, 0, 1, 0, 0, 0, 1});
    if (zoom) a.camera_yfov = channel(1, {0.5f, 0.4f});
    a.yfov = 0.5;
    a.aspect = 4.0 / 3;
    a.znear = 0.25;
    a.zfar = 40;
    return a;
  }

  static tinygltf::Model load(const std::string& file) {
    tinygltf::TinyGLTF loader;
    tinygltf::Model model;
    std::string error, warning;
    const bool ok = gltf_format(file) == GltfFormat::binary
                        ? loader.LoadBinaryFromFile(&model, &error, &warning, file)
                        : loader.LoadASCIIFromFile(&model, &error, &warning, file);
    EXPECT_TRUE(ok) << error;
    return model;
  }

  // The asset's JSON: the whole .gltf, or a .glb's JSON chunk (after its 12-byte
  // header and the chunk's length and type).
  static nlohmann::json json_of(const std::string& file) {
    std::string text = contents(file);
    if (gltf_format(file) == GltfFormat::binary) {
      std::uint32_t length = 0;
      std::memcpy(&length, text.data() + 12, 4);
      text = text.substr(20, length);
    }
    return nlohmann::json::parse(text);
  }
};

int node_named(const tinygltf::Model& model, const std::string& name) {
  for (std::size_t i = 0; i < model.nodes.size(); ++i) {
    if (model.nodes[i].name == name) return static_cast<int>(i);
  }
  return -1;
}

template <typename T>
std::vector<T> read_accessor(const tinygltf::Model& model, int index) {
  const tinygltf::Accessor& accessor = model.accessors[static_cast<std::size_t>(index)];
  const tinygltf::BufferView& view =
      model.bufferViews[static_cast<std::size_t>(accessor.bufferView)];
  const auto& data = model.buffers[static_cast<std::size_t>(view.buffer)].data;
  const std::size_t components = static_cast<std::size_t>(
      tinygltf::GetNumComponentsInType(static_cast<std::uint32_t>(accessor.type)));
  std::vector<T> out(accessor.count * components);
  std::memcpy(out.data(), data.data() + view.byteOffset + accessor.byteOffset,
              out.size() * sizeof(T));
  return out;
}

TEST(GltfFormat, ComesFromTheExtension) {
  EXPECT_EQ(gltf_format("a/b.glb"), GltfFormat::binary);
  EXPECT_EQ(gltf_format("B.GLTF"), GltfFormat::text);
  EXPECT_FALSE(gltf_format("b.obj").has_value());
  EXPECT_FALSE(gltf_format("glb").has_value());
  EXPECT_EQ(gltf_buffer_path("out/fly-by.gltf"), "out/fly-by.bin");
}

// Write -> parse: the scene, the nodes at the first frame's pose, the camera, the
// channels with their samplers, in both formats.
TEST_F(GltfWriter, ReadsBackAsWritten) {
  for (const char* name : {"a.glb", "a.gltf"}) {
    const std::string file = path(name);
    GltfFile(file, *gltf_format(file), shown_by(nullptr, 1.0)).write(animation(false));
    const tinygltf::Model model = load(file);
    ASSERT_EQ(model.scenes.size(), 1u);
    const int object = node_named(model, "object"), camera = node_named(model, "camera");
    ASSERT_GE(object, 0);
    ASSERT_GE(camera, 0);
    EXPECT_EQ(model.scenes[0].nodes, (std::vector<int>{object, camera}));
    const tinygltf::Node& o = model.nodes[static_cast<std::size_t>(object)];
    EXPECT_EQ(o.translation, (std::vector<double>{1, 2, -3}));
    EXPECT_EQ(o.rotation, (std::vector<double>{0, 0, 0, 1}));
    ASSERT_GE(o.mesh, 0);
    EXPECT_EQ(model.meshes[static_cast<std::size_t>(o.mesh)].primitives.size(), 5u);
    const tinygltf::Camera& lens = model.cameras[static_cast<std::size_t>(
        model.nodes[static_cast<std::size_t>(camera)].camera)];
    EXPECT_EQ(lens.type, "perspective");
    EXPECT_DOUBLE_EQ(lens.perspective.yfov, 0.5);
    EXPECT_DOUBLE_EQ(lens.perspective.aspectRatio, 4.0 / 3);
    EXPECT_DOUBLE_EQ(lens.perspective.znear, 0.25);
    EXPECT_DOUBLE_EQ(lens.perspective.zfar, 40);
    ASSERT_EQ(model.animations.size(), 1u);
    const tinygltf::Animation& motion = model.animations[0];
    ASSERT_EQ(motion.channels.size(), 4u);
    const struct {
      int node;
      const char* path;
      std::vector<float> values;
    } expected[] = {{object, "translation", {1, 2, -3, 4, 5, -6}},
                    {object, "rotation", {0, 0, 0, 1, 0, 0.6f, 0, 0.8f}},
                    {camera, "translation", {0, 1, 10, 0, 1, 12}},
                    {camera, "rotation", {0, 0, 0, 1, 0, 0, 0, 1}}};
    for (std::size_t i = 0; i < 4; ++i) {
      const tinygltf::AnimationChannel& channel = motion.channels[i];
      EXPECT_EQ(channel.target_node, expected[i].node);
      EXPECT_EQ(channel.target_path, expected[i].path);
      const tinygltf::AnimationSampler& sampler =
          motion.samplers[static_cast<std::size_t>(channel.sampler)];
      EXPECT_EQ(sampler.interpolation, "LINEAR");
      EXPECT_EQ(read_accessor<float>(model, sampler.input), (std::vector<float>{0, 1}));
      EXPECT_EQ(read_accessor<float>(model, sampler.output), expected[i].values) << i;
    }
    EXPECT_TRUE(model.extensionsUsed.empty());
  }
  EXPECT_TRUE(fs::exists(path("a.bin")));
}

// Mirrored into glTF's axes, the glider is wound the other way: counter-clockwise
// seen from outside, in a right-handed frame, as glTF wants, so every face's normal by
// the winding agrees with its vertices' normals; and the green wing is now on -z.
TEST_F(GltfWriter, TheMirroredGliderIsWoundForGltf) {
  const std::string file = path("g.glb");
  GltfFile(file, GltfFormat::binary, shown_by(nullptr, 2.0)).write(animation(false));
  const tinygltf::Model model = load(file);
  std::size_t triangles = 0;
  for (const tinygltf::Primitive& primitive : model.meshes.at(0).primitives) {
    const auto positions = read_accessor<float>(model, primitive.attributes.at("POSITION"));
    const auto normals = read_accessor<float>(model, primitive.attributes.at("NORMAL"));
    const auto indices = read_accessor<std::uint16_t>(model, primitive.indices);
    const auto at = [](const std::vector<float>& v, std::size_t i) {
      return Vec3{v[3 * i], v[3 * i + 1], v[3 * i + 2]};
    };
    for (std::size_t i = 0; i < indices.size(); i += 3) {
      const Vec3 a = at(positions, indices[i]), b = at(positions, indices[i + 1]),
                 c = at(positions, indices[i + 2]);
      const Vec3 n =
          at(normals, indices[i]) + at(normals, indices[i + 1]) + at(normals, indices[i + 2]);
      EXPECT_GT(dot(cross(b - a, c - a), n), 0) << "triangle " << i / 3;
      ++triangles;
    }
    const tinygltf::Material& material =
        model.materials.at(static_cast<std::size_t>(primitive.material));
    if (material.name == "glider green") {
      for (std::size_t i = 0; i < positions.size(); i += 3) EXPECT_LE(positions[i + 2], 0);
    }
    EXPECT_EQ(material.pbrMetallicRoughness.metallicFactor, 0);
  }
  EXPECT_GT(triangles, 500u);
}

// The zoom is a channel with no target node (KHR_animation_pointer's rule), which
// tinygltf 2.7 would write as -1: the file must say no node at all.
TEST_F(GltfWriter, TheZoomPointsAtTheLensWithNoTargetNode) {
  for (const char* name : {"z.gltf", "z.glb"}) {
    const std::string file = path(name);
    GltfFile(file, *gltf_format(file), shown_by(nullptr, 1.0)).write(animation(true));
    const nlohmann::json json = json_of(file);
    EXPECT_EQ(json["extensionsUsed"], nlohmann::json::array({"KHR_animation_pointer"}));
    EXPECT_FALSE(json.contains("extensionsRequired"));
    const auto& channel = json["animations"][0]["channels"][4];
    EXPECT_FALSE(channel["target"].contains("node")) << channel.dump();
    EXPECT_EQ(channel["target"]["path"], "pointer");
    EXPECT_EQ(channel["target"]["extensions"]["KHR_animation_pointer"]["pointer"],
              "/cameras/0/perspective/yfov");
    for (const auto& other : json["animations"][0]["channels"]) {
      if (other["target"]["path"] != "pointer") {
        EXPECT_GE(other["target"]["node"], 0);
      }
    }
  }
}

TEST_F(GltfWriter, AnUnchangedAssetKeepsItsFileAndTime) {
  const std::string file = path("u.gltf");
  EXPECT_EQ(GltfFile(file, GltfFormat::text, shown_by(nullptr, 1.0)).write(animation(false)),
            WriteResult::written);
  const auto gltf_time = fs::last_write_time(file), bin_time = fs::last_write_time(path("u.bin"));
  EXPECT_EQ(GltfFile(file, GltfFormat::text, shown_by(nullptr, 1.0)).write(animation(false)),
            WriteResult::unchanged);
  EXPECT_EQ(fs::last_write_time(file), gltf_time);
  EXPECT_EQ(fs::last_write_time(path("u.bin")), bin_time);
  EXPECT_EQ(GltfFile(file, GltfFormat::text, shown_by(nullptr, 1.0)).write(animation(true)),
            WriteResult::written);
}

// A --gltf-mesh's scene becomes the object's children, with its meshes and materials;
// its own scenes give way to the asset's one.
TEST_F(GltfWriter, AUsersModelBecomesTheObject) {
  const std::string model_file = path("model.glb");
  GltfFile(model_file, GltfFormat::binary, shown_by(nullptr, 3.0)).write(animation(false));
  const std::string file = path("with-model.gltf");
  const GltfMesh mesh = read_gltf_mesh(model_file);
  GltfFile(file, GltfFormat::text, shown_by(&mesh, 1.0)).write(animation(false));
  const tinygltf::Model model = load(file);
  // The model has nodes named object and camera too: ours are the scene's roots.
  const int object_node = model.scenes.at(0).nodes.at(0);
  const tinygltf::Node& object = model.nodes.at(static_cast<std::size_t>(object_node));
  EXPECT_EQ(object.name, "object");
  EXPECT_EQ(object.mesh, -1);
  // The model's own object and camera nodes.
  ASSERT_EQ(object.children.size(), 2u);
  EXPECT_EQ(model.nodes.at(static_cast<std::size_t>(object.children[0])).mesh, 0);
  EXPECT_EQ(model.scenes.size(), 1u);
  // Ours first, the model's own after it.
  ASSERT_EQ(model.animations.size(), 2u);
  EXPECT_EQ(model.animations[0].channels[0].target_node, object_node);
  EXPECT_EQ(model.buffers.size(), 1u);
}

// A triangle in a model of its own: two buffers, the first 6 bytes long, a camera, and
// the extensions `extensions` uses.
std::string triangle_model(const std::string& extensions = "[]") {
  return R"({"asset": {"version": "2.0"}, "extensionsUsed": )" + extensions +
         R"(,
 "buffers": [{"uri": "data:application/octet-stream;base64,AAABAAIA", "byteLength": 6},
             {"uri": "data:application/octet-stream;base64,)"
         R"(AAAAAAAAAAAAAAAAAACAPwAAAAAAAAAAAAAAAAAAgD8AAAAA", "byteLength": 36}],
 "bufferViews": [{"buffer": 0, "byteLength": 6, "target": 34963},
                 {"buffer": 1, "byteLength": 36, "target": 34962}],
 "accessors": [{"bufferView": 0, "componentType": 5123, "count": 3, "type": "SCALAR"},
               {"bufferView": 1, "componentType": 5126, "count": 3, "type": "VEC3",
                "min": [0, 0, 0], "max": [1, 1, 0]}],
 "materials": [{"name": "triangle's"}],
 "meshes": [{"name": "triangle", "primitives": [{"attributes": {"POSITION": 1}, "indices": 0,
                                                 "material": 0}]}],
 "cameras": [{"type": "perspective", "perspective": {"yfov": 1.0, "znear": 0.1, "zfar": 100}}],
 "nodes": [{"name": "triangle", "mesh": 0}, {"name": "own camera", "camera": 0}],
 "scenes": [{"nodes": [0, 1]}], "scene": 0})";
}

// The channels of `names`, each object's those of animation(false)'s one.
GltfAnimation animation_of(const GltfAnimation& one, const std::vector<std::string>& names) {
  GltfAnimation a = one;
  a.objects.clear();
  for (const std::string& name : names) {
    a.objects.push_back(one.objects[0]);
    a.objects.back().name = name;
  }
  return a;
}

// Objects of a scene file share what glTF lets them: a glider mesh for one radius, the
// gliders' materials, a model's meshes for every object it shows (each with nodes of
// its own, which the model's own animation moves too); a second model is appended with
// every index moved to its place.
TEST_F(GltfWriter, ObjectsShareTheirMeshesAndEachHasItsNode) {
  const std::string glider_file = path("glider.glb");
  GltfFile(glider_file, GltfFormat::binary, shown_by(nullptr, 3.0)).write(animation(false));
  std::ofstream(path("triangle.gltf")) << triangle_model();
  const auto glider = std::make_shared<const GltfMesh>(read_gltf_mesh(glider_file));
  // The same file read again, as for two `mesh FILE` lines.
  const auto glider_again = std::make_shared<const GltfMesh>(read_gltf_mesh(glider_file));
  const auto triangle = std::make_shared<const GltfMesh>(read_gltf_mesh(path("triangle.gltf")));
  std::deque<PlannedObject> objects;
  const std::vector<std::string> names = {"a", "b", "c", "d", "e", "f"};
  for (std::size_t i = 0; i < names.size(); ++i) {
    PlannedObject& object = objects.emplace_back();
    object.name = names[i];
    object.radius = i == 2 ? 0.5 : 1;
  }
  objects[3].mesh = glider;
  objects[4].mesh = glider_again;
  objects[5].mesh = triangle;
  const std::string file = path("scene.glb");
  GltfFile(file, GltfFormat::binary, objects).write(animation_of(animation(false), names));
  const tinygltf::Model model = load(file);
  const std::vector<int>& roots = model.scenes.at(0).nodes;
  ASSERT_EQ(roots.size(), 7u);
  const auto node = [&](std::size_t i) -> const tinygltf::Node& {
    return model.nodes.at(static_cast<std::size_t>(roots[i]));
  };
  for (std::size_t i = 0; i < names.size(); ++i) EXPECT_EQ(node(i).name, names[i]);
  EXPECT_EQ(node(6).name, "camera");
  // a and b: one glider; c: another, of its radius, in the same materials.
  EXPECT_GE(node(0).mesh, 0);
  EXPECT_EQ(node(0).mesh, node(1).mesh);
  ASSERT_GE(node(2).mesh, 0);
  EXPECT_NE(node(2).mesh, node(0).mesh);
  const auto& a_parts = model.meshes.at(static_cast<std::size_t>(node(0).mesh)).primitives;
  const auto& c_parts = model.meshes.at(static_cast<std::size_t>(node(2).mesh)).primitives;
  ASSERT_EQ(a_parts.size(), c_parts.size());
  for (std::size_t p = 0; p < a_parts.size(); ++p)
    EXPECT_EQ(a_parts[p].material, c_parts[p].material);
  // d and e: the glider model once, under two node trees of its own.
  ASSERT_EQ(node(3).children.size(), 2u);
  ASSERT_EQ(node(4).children.size(), 2u);
  std::set<int> meshes_shown;
  for (std::size_t c = 0; c < 2; ++c) {
    const int mine = node(3).children[c], theirs = node(4).children[c];
    EXPECT_NE(mine, theirs);
    EXPECT_EQ(model.nodes.at(static_cast<std::size_t>(mine)).name,
              model.nodes.at(static_cast<std::size_t>(theirs)).name);
    EXPECT_EQ(model.nodes.at(static_cast<std::size_t>(mine)).mesh,
              model.nodes.at(static_cast<std::size_t>(theirs)).mesh);
  }
  // The glider model's own animation moves both trees: its four channels each twice.
  ASSERT_EQ(model.animations.size(), 2u);
  EXPECT_EQ(model.animations[1].channels.size(), 8u);
  // Every mesh: the model's glider, the triangle, and the two of a, b and c.
  EXPECT_EQ(model.meshes.size(), 4u);
  // f: the triangle's indices, positions and material found where they were moved to.
  ASSERT_EQ(node(5).children.size(), 2u);
  const tinygltf::Node& shown = model.nodes.at(static_cast<std::size_t>(node(5).children[0]));
  ASSERT_GE(shown.mesh, 0);
  const tinygltf::Mesh& mesh = model.meshes.at(static_cast<std::size_t>(shown.mesh));
  EXPECT_EQ(mesh.name, "triangle");
  const tinygltf::Primitive& p = mesh.primitives.at(0);
  EXPECT_EQ(read_accessor<std::uint16_t>(model, p.indices), (std::vector<std::uint16_t>{0, 1, 2}));
  EXPECT_EQ(read_accessor<float>(model, p.attributes.at("POSITION")),
            (std::vector<float>{0, 0, 0, 1, 0, 0, 0, 1, 0}));
  EXPECT_EQ(model.materials.at(static_cast<std::size_t>(p.material)).name, "triangle's");
  const tinygltf::Node& own_camera = model.nodes.at(static_cast<std::size_t>(node(5).children[1]));
  EXPECT_EQ(own_camera.name, "own camera");
  EXPECT_EQ(model.cameras.at(static_cast<std::size_t>(own_camera.camera)).perspective.zfar, 100);
  // The asset's camera is the last.
  EXPECT_EQ(node(6).camera, static_cast<int>(model.cameras.size()) - 1);
}

// An extension that may name an index cannot be kept in a second model, whose indices
// move; the first model keeps it as it is.
TEST_F(GltfWriter, ASecondModelMayNotUseAnExtensionThatNamesIndices) {
  std::ofstream(path("lit.gltf")) << triangle_model(R"(["KHR_lights_punctual"])");
  std::ofstream(path("plain.gltf")) << triangle_model(R"(["KHR_materials_unlit"])");
  const auto lit = std::make_shared<const GltfMesh>(read_gltf_mesh(path("lit.gltf")));
  const auto plain = std::make_shared<const GltfMesh>(read_gltf_mesh(path("plain.gltf")));
  const auto scene = [&](std::shared_ptr<const GltfMesh> first,
                         std::shared_ptr<const GltfMesh> second) {
    std::deque<PlannedObject> objects(2);
    objects[0].name = "one";
    objects[0].mesh = std::move(first);
    objects[1].name = "two";
    objects[1].mesh = std::move(second);
    return objects;
  };
  try {
    GltfFile(path("a.glb"), GltfFormat::binary, scene(plain, lit));
    ADD_FAILURE() << "a second model with KHR_lights_punctual was taken";
  } catch (const GltfError& e) {
    EXPECT_NE(std::string(e.what()).find("lit.gltf' (the mesh of object two) uses "
                                         "KHR_lights_punctual"),
              std::string::npos)
        << e.what();
  }
  EXPECT_FALSE(fs::exists(path("a.glb")));
  EXPECT_NO_THROW(GltfFile(path("b.glb"), GltfFormat::binary, scene(lit, plain))
                      .write(animation_of(animation(false), {"one", "two"})));
}

TEST_F(GltfWriter, ErrorsNameTheFileAndLeaveNothing) {
  const auto message = [](auto&& make) {
    try {
      make();
    } catch (const GltfError& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  std::ofstream(path("plain")) << "a file, not a folder\n";
  EXPECT_NE(message([&] {
              GltfFile(path("plain/a.glb"), GltfFormat::binary, shown_by(nullptr, 1));
            }).find("--gltf: "),
            std::string::npos);
  // Nothing of any failed asset, temporaries included.
  for (const auto& entry : fs::directory_iterator(dir_)) {
    const std::string name = entry.path().filename().string();
    EXPECT_TRUE(name == "plain") << name;
  }
}

// A --gltf-mesh with two buffers, the first 6 bytes long (not a multiple of 4), and a
// camera of its own: the buffers merged with every view still on its data, and the
// zoom pointing at keyframe's camera, not the model's.
TEST_F(GltfWriter, AModelsBuffersAndCameraKeepTheirPlaces) {
  const std::string model_file = path("two-buffers.gltf");
  std::ofstream(model_file) << triangle_model();
  const std::string file = path("with-buffers.glb");
  const GltfMesh mesh = read_gltf_mesh(model_file);
  GltfFile(file, GltfFormat::binary, shown_by(&mesh, 1.0)).write(animation(false));
  const tinygltf::Model model = load(file);
  ASSERT_EQ(model.buffers.size(), 1u);
  // Each of the model's buffers starts on a multiple of 4, as glTF's floats need.
  for (const tinygltf::BufferView& view : model.bufferViews) EXPECT_EQ(view.byteOffset % 4, 0u);
  const tinygltf::Primitive& triangle = model.meshes.at(0).primitives.at(0);
  EXPECT_EQ(read_accessor<std::uint16_t>(model, triangle.indices),
            (std::vector<std::uint16_t>{0, 1, 2}));
  EXPECT_EQ(read_accessor<float>(model, triangle.attributes.at("POSITION")),
            (std::vector<float>{0, 0, 0, 1, 0, 0, 0, 1, 0}));

  const std::string zoomed = path("with-buffers.gltf");
  GltfFile(zoomed, GltfFormat::text, shown_by(&mesh, 1.0)).write(animation(true));
  const nlohmann::json json = nlohmann::json::parse(contents(zoomed));
  ASSERT_EQ(json["cameras"].size(), 2u);
  EXPECT_EQ(json["cameras"][1]["name"], "camera");
  EXPECT_EQ(json["animations"][0]["channels"][4]["target"]["extensions"]["KHR_animation_pointer"]
                ["pointer"],
            "/cameras/1/perspective/yfov");
}

// A .gltf whose JSON is the same but whose buffer changed: written, not unchanged.
TEST_F(GltfWriter, AChangeInTheBufferAloneIsWritten) {
  const std::string file = path("b.gltf");
  GltfFile(file, GltfFormat::text, shown_by(nullptr, 1.0)).write(animation(false));
  const std::string json = contents(file), buffer = contents(path("b.bin"));
  GltfAnimation moved = animation(false);
  moved.objects[0].translation.values[4] = 7;  // the second key's y: in the .bin alone
  EXPECT_EQ(GltfFile(file, GltfFormat::text, shown_by(nullptr, 1.0)).write(std::move(moved)),
            WriteResult::written);
  EXPECT_EQ(contents(file), json);
  EXPECT_NE(contents(path("b.bin")), buffer);
}

}  // namespace
}  // namespace keyframe

namespace keyframe {
namespace {

// A model as keyframe writes it (a .gltf and its .bin), edited: a --gltf-mesh that is
// broken in one way.
class BrokenModel : public GltfWriter {
 protected:
  std::string model_with(const char* name, const std::function<void(nlohmann::json&)>& edit) {
    const std::string base = path("base.gltf");
    if (!fs::exists(base))
      GltfFile(base, GltfFormat::text, shown_by(nullptr, 1.0)).write(animation(false));
    nlohmann::json json = nlohmann::json::parse(contents(base));
    edit(json);
    const std::string file = path(name);
    std::ofstream(file) << json.dump(2);
    return file;
  }
  std::string error_for(const std::string& model) {
    try {
      const GltfMesh mesh = read_gltf_mesh(model);
      GltfFile(path("out.glb"), GltfFormat::binary, shown_by(&mesh, 1.0)).write(animation(false));
    } catch (const GltfMeshError& e) {
      return e.what();
    }
    return "no error";
  }
};

TEST_F(BrokenModel, NodesOutOfRangeOrInACycleAreNamedNotFollowed) {
  const struct {
    const char* name;
    std::function<void(nlohmann::json&)> edit;
    const char* message;
  } cases[] = {
      {"cycle.gltf",
       [](nlohmann::json& j) {
         j["nodes"][0]["children"] = {1};
         j["nodes"][1]["children"] = {0};
         j["scenes"][0]["nodes"] = nlohmann::json::array();
       },
       "has two parents, or is its own child|is in a cycle"},
      {"self.gltf", [](nlohmann::json& j) { j["nodes"][0]["children"] = {0}; },
       "has two parents, or is its own child"},
      {"child.gltf", [](nlohmann::json& j) { j["nodes"][0]["children"] = {9}; },
       "node 0 names node 9, which does not exist"},
      {"root.gltf", [](nlohmann::json& j) { j["scenes"][0]["nodes"] = {9}; },
       "scene 0 names node 9, which does not exist"},
      {"scene.gltf", [](nlohmann::json& j) { j["scene"] = 5; },
       "the default scene 5 does not exist"},
      {"nonroot.gltf",
       [](nlohmann::json& j) {
         j["nodes"][0]["children"] = {1};
         j["scenes"][0]["nodes"] = {0, 1};
       },
       "scene 0 names node 1, which is not a root"},
      {"version.gltf", [](nlohmann::json& j) { j["asset"]["version"] = "1.0"; },
       "it is glTF 1.0, not 2.0"},
  };
  for (const auto& c : cases) {
    const std::string message = error_for(model_with(c.name, c.edit));
    EXPECT_NE(message.find("is not a valid glTF asset: "), std::string::npos) << message;
    EXPECT_TRUE(std::regex_search(message, std::regex(c.message))) << c.name << ": " << message;
  }
  EXPECT_FALSE(fs::exists(path("out.glb")));
}

// The model's .bin is an input: an asset (or its .bin) written over it is refused.
TEST_F(BrokenModel, TheAssetMayNotOverwriteTheModelsOwnFiles) {
  const std::string model = model_with("model.gltf", [](nlohmann::json&) {});
  const std::string bin_before = contents(path("base.bin"));
  const GltfMesh mesh = read_gltf_mesh(model);
  try {
    GltfFile(path("base.gltf"), GltfFormat::text, shown_by(&mesh, 1.0));
    ADD_FAILURE() << "no error";
  } catch (const GltfError& e) {
    EXPECT_NE(std::string(e.what()).find("base.bin', a file of the --gltf-mesh model"),
              std::string::npos)
        << e.what();
  }
  EXPECT_EQ(contents(path("base.bin")), bin_before);
}

// A model's camera without zfar (an infinite projection) keeps none: tinygltf would
// write 0, which glTF forbids.
TEST_F(BrokenModel, AnInfiniteCameraStaysInfinite) {
  const std::string model = model_with(
      "infinite.gltf", [](nlohmann::json& j) { j["cameras"][0]["perspective"].erase("zfar"); });
  for (const char* name : {"with-infinite.gltf", "with-infinite.glb"}) {
    const std::string file = path(name);
    const GltfMesh mesh = read_gltf_mesh(model);
    GltfFile(file, *gltf_format(file), shown_by(&mesh, 1.0)).write(animation(false));
    const nlohmann::json json = json_of(file);
    ASSERT_EQ(json["cameras"].size(), 2u);
    EXPECT_FALSE(json["cameras"][0]["perspective"].contains("zfar")) << name;
    EXPECT_GT(json["cameras"][1]["perspective"]["zfar"], 0) << name;
  }
}

}  // namespace
}  // namespace keyframe
