// --gltf-mesh as triangles for the viewer (gltf/gltf_mesh_parts.hpp): the node's
// transform applied, mirrored into POV-Ray's axes, wound outwards there, coloured by
// the material.
#include <gtest/gtest.h>
#include <tiny_gltf.h>

#include <cstring>
#include <fstream>
#include <string>
#include <vector>

#include "keyframe/gltf/gltf_animation.hpp"
#include "keyframe/gltf/gltf_mesh_parts.hpp"
#include "keyframe/input/gltf_mesh.hpp"
#include "temp_folder.hpp"

namespace keyframe {
namespace {

class MeshParts : public test::TempFolderTest {
 protected:
  // One triangle in the xy plane, wound counter-clockwise seen from +z (its outside in
  // glTF), under a node translated by (1, 2, 3) and scaled by 2.
  std::string write_triangle(bool with_normals) {
    tinygltf::Model model;
    model.asset.version = "2.0";
    const std::vector<float> positions{0, 0, 0, 1, 0, 0, 0, 1, 0};
    const std::vector<float> normals{0, 0, 1, 0, 0, 1, 0, 0, 1};
    tinygltf::Buffer buffer;
    buffer.data.resize((positions.size() + normals.size()) * 4);
    std::memcpy(buffer.data.data(), positions.data(), positions.size() * 4);
    std::memcpy(buffer.data.data() + positions.size() * 4, normals.data(), normals.size() * 4);
    model.buffers.push_back(buffer);
    for (int i = 0; i < 2; ++i) {
      tinygltf::BufferView view;
      view.buffer = 0;
      view.byteOffset = static_cast<std::size_t>(i) * 36;
      view.byteLength = 36;
      model.bufferViews.push_back(view);
      tinygltf::Accessor accessor;
      accessor.bufferView = i;
      accessor.componentType = TINYGLTF_COMPONENT_TYPE_FLOAT;
      accessor.type = TINYGLTF_TYPE_VEC3;
      accessor.count = 3;
      accessor.minValues = {0, 0, i == 0 ? 0.0 : 1.0};
      accessor.maxValues = {i == 0 ? 1.0 : 0.0, i == 0 ? 1.0 : 0.0, i == 0 ? 0.0 : 1.0};
      model.accessors.push_back(accessor);
    }
    tinygltf::Material material;
    material.pbrMetallicRoughness.baseColorFactor = {0.2, 0.4, 0.6, 1};
    model.materials.push_back(material);
    tinygltf::Primitive primitive;
    primitive.attributes["POSITION"] = 0;
    if (with_normals) primitive.attributes["NORMAL"] = 1;
    primitive.material = 0;
    primitive.mode = TINYGLTF_MODE_TRIANGLES;
    tinygltf::Mesh mesh;
    mesh.primitives.push_back(primitive);
    model.meshes.push_back(mesh);
    tinygltf::Node node;
    node.mesh = 0;
    node.translation = {1, 2, 3};
    node.scale = {2, 2, 2};
    model.nodes.push_back(node);
    tinygltf::Scene scene;
    scene.nodes = {0};
    model.scenes.push_back(scene);
    model.defaultScene = 0;
    const std::string file = path(with_normals ? "normals.gltf" : "flat.gltf");
    tinygltf::TinyGLTF writer;
    EXPECT_TRUE(writer.WriteGltfSceneToFile(&model, file, true, true, true, false));
    return file;
  }
};

TEST_F(MeshParts, AreMirroredIntoPovRaysAxesAndWoundOutwards) {
  for (bool with_normals : {true, false}) {
    const std::vector<MeshPart> parts =
        gltf_mesh_parts(read_gltf_mesh(write_triangle(with_normals)));
    ASSERT_EQ(parts.size(), 1u);
    const MeshPart& part = parts[0];
    EXPECT_DOUBLE_EQ(part.colour.x, 0.2);
    EXPECT_DOUBLE_EQ(part.colour.z, 0.6);
    ASSERT_EQ(part.indices.size(), 3u);
    const Vec3 a = part.positions[part.indices[0]], b = part.positions[part.indices[1]],
               c = part.positions[part.indices[2]];
    // Scaled by 2 about the node's origin, moved to (1, 2, 3), then z -> -z.
    for (const Vec3 p : {a, b, c}) EXPECT_DOUBLE_EQ(p.z, -3);
    double xs = a.x + b.x + c.x, ys = a.y + b.y + c.y;
    EXPECT_DOUBLE_EQ(xs, 1 * 3 + 2);
    EXPECT_DOUBLE_EQ(ys, 2 * 3 + 2);
    // glTF's outside, +z, is -z in POV-Ray's axes, and the winding says so.
    const Vec3 out = cross(b - a, c - a);
    EXPECT_LT(out.z, 0) << (with_normals ? "with normals" : "flat");
    for (std::uint32_t i : part.indices) EXPECT_NEAR(part.normals[i].z, -1, 1e-12);
  }
}

// A model with a mesh whose only primitive is lines: nothing to draw.
TEST_F(MeshParts, AModelWithNoTrianglesIsAnError) {
  std::ofstream(path("lines.gltf")) << R"({"asset": {"version": "2.0"},
 "meshes": [{"primitives": [{"attributes": {}, "mode": 1}]}],
 "nodes": [{"mesh": 0}], "scenes": [{"nodes": [0]}]})";
  try {
    gltf_mesh_parts(read_gltf_mesh(path("lines.gltf")));
    ADD_FAILURE() << "no error";
  } catch (const GltfError& e) {
    EXPECT_EQ(std::string(e.what()),
              "--gltf-mesh: '" + path("lines.gltf") + "' has no triangles in its scene");
  }
}

}  // namespace
}  // namespace keyframe
