// sphere_glb OUT.glb RADIUS [X Y Z]
//
// Writes a UV sphere about the origin, or about (X, Y, Z), as a binary glTF 2.0 asset: 64 segments around
// y and 32 stacks from pole to pole, POSITION and NORMAL (float32) and uint16
// triangle indices, one node, one mesh, one white material (baseColorFactor 1, 1, 1, 1).
// It is the --gltf-mesh of the viewer's matte test (tests/view/matte-agreement), where
// POV-Ray draws the true sphere of RADIUS (tests/view/ball.inc).
//
// keyframe takes a --gltf-mesh in its own units, never rescaled to --object-radius
// (docs/gltf.md), so the test writes one sphere a scale, of radius --object-radius.
//
// A polyhedron's silhouette is its edges: inscribed in a sphere of radius v, its
// silhouette lies between v cos^2(pi/64) (the middle of a quad's diagonal) and v (a
// vertex). The vertices are put at v = 2 RADIUS / (1 + cos^2(pi/64)), so that the
// silhouette is within 0.12 % of the true sphere's either way, where vertices on the
// sphere would make the mesh up to 0.24 % smaller than it.
//
// (X, Y, Z) is the centre in the object's own POV-Ray axes, as a template would place
// it (tests/view/ball-offset.inc): the asset holds it mirrored, at (X, Y, -Z) in glTF's
// axes, which keyframe mirrors back (docs/gltf.md).
#include <tiny_gltf.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <iostream>
#include <limits>
#include <string>
#include <vector>

#include "checker.hpp"

namespace {

constexpr int kSegments = 64;  // around y
constexpr int kStacks = 32;    // from the pole at +y to the pole at -y
constexpr double kPi = 3.14159265358979323846;

template <typename T>
void append_bytes(std::vector<unsigned char>& data, const std::vector<T>& values) {
  const std::size_t at = data.size();
  data.resize(at + values.size() * sizeof(T));
  std::memcpy(data.data() + at, values.data(), values.size() * sizeof(T));
  while (data.size() % 4 != 0) data.push_back(0);  // the next view starts aligned
}

int add_view(tinygltf::Model& model, std::size_t offset, std::size_t length, int target) {
  tinygltf::BufferView view;
  view.buffer = 0;
  view.byteOffset = offset;
  view.byteLength = length;
  view.target = target;
  model.bufferViews.push_back(view);
  return static_cast<int>(model.bufferViews.size() - 1);
}

}  // namespace

int main(int argc, char** argv) {
  const keyframe::test::Checker checker{"sphere_glb", "OUT.glb RADIUS [X Y Z]"};
  checker.expect_arguments(argc, {2, 5});
  const double radius = checker.number(argv[2], "RADIUS");
  if (!(radius > 0)) checker.refuse("RADIUS", argv[2], "not greater than 0");
  double centre[3] = {0, 0, 0};  // in glTF's axes: POV-Ray's z mirrored
  if (argc == 6) {
    centre[0] = checker.number(argv[3], "X");
    centre[1] = checker.number(argv[4], "Y");
    centre[2] = -checker.number(argv[5], "Z");
  }
  const double step = kPi / kStacks;  // the same angle a segment spans around y
  const double vertex_radius = 2 * radius / (1 + std::cos(step / 2) * std::cos(step / 2));

  // (kStacks + 1) rings of kSegments + 1 vertices: the seam and the poles repeated, so
  // that each quad has its own four corners (and a normal each, the sphere's).
  std::vector<float> positions, normals;
  float low[3], high[3];
  for (int c = 0; c < 3; ++c) {
    low[c] = std::numeric_limits<float>::max();
    high[c] = std::numeric_limits<float>::lowest();
  }
  for (int stack = 0; stack <= kStacks; ++stack) {
    const double polar = stack * step;
    for (int segment = 0; segment <= kSegments; ++segment) {
      const double azimuth = 2 * kPi * segment / kSegments;
      const double n[3] = {std::sin(polar) * std::cos(azimuth), std::cos(polar),
                           -std::sin(polar) * std::sin(azimuth)};
      for (int c = 0; c < 3; ++c) {
        const float p = static_cast<float>(centre[c] + vertex_radius * n[c]);
        positions.push_back(p);
        normals.push_back(static_cast<float>(n[c]));
        low[c] = std::min(low[c], p);
        high[c] = std::max(high[c], p);
      }
    }
  }
  // Counter-clockwise seen from outside (glTF's front faces); the quads at the poles
  // are one triangle each, the other being a point.
  std::vector<std::uint16_t> indices;
  const auto vertex = [](int stack, int segment) {
    return static_cast<std::uint16_t>(stack * (kSegments + 1) + segment);
  };
  for (int stack = 0; stack < kStacks; ++stack) {
    for (int segment = 0; segment < kSegments; ++segment) {
      const std::uint16_t a = vertex(stack, segment), b = vertex(stack + 1, segment);
      const std::uint16_t c = vertex(stack + 1, segment + 1), d = vertex(stack, segment + 1);
      if (stack != 0) indices.insert(indices.end(), {a, b, d});
      if (stack != kStacks - 1) indices.insert(indices.end(), {d, b, c});
    }
  }

  tinygltf::Model model;
  model.asset.version = "2.0";
  model.asset.generator = "keyframe tests/checkers/sphere_glb";
  tinygltf::Buffer buffer;
  append_bytes(buffer.data, positions);
  const std::size_t normals_at = buffer.data.size();
  append_bytes(buffer.data, normals);
  const std::size_t indices_at = buffer.data.size();
  append_bytes(buffer.data, indices);
  model.buffers.push_back(buffer);
  const std::size_t vertex_bytes = positions.size() * sizeof(float);
  const int position_view = add_view(model, 0, vertex_bytes, TINYGLTF_TARGET_ARRAY_BUFFER);
  const int normal_view = add_view(model, normals_at, vertex_bytes, TINYGLTF_TARGET_ARRAY_BUFFER);
  const int index_view = add_view(model, indices_at, indices.size() * sizeof(std::uint16_t),
                                  TINYGLTF_TARGET_ELEMENT_ARRAY_BUFFER);

  tinygltf::Accessor position;
  position.bufferView = position_view;
  position.componentType = TINYGLTF_COMPONENT_TYPE_FLOAT;
  position.count = positions.size() / 3;
  position.type = TINYGLTF_TYPE_VEC3;
  position.minValues = {low[0], low[1], low[2]};  // glTF requires POSITION's bounds
  position.maxValues = {high[0], high[1], high[2]};
  tinygltf::Accessor normal = position;
  normal.bufferView = normal_view;
  normal.minValues.clear();
  normal.maxValues.clear();
  tinygltf::Accessor index;
  index.bufferView = index_view;
  index.componentType = TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT;
  index.count = indices.size();
  index.type = TINYGLTF_TYPE_SCALAR;
  model.accessors = {position, normal, index};

  tinygltf::Material material;
  material.name = "white";
  material.pbrMetallicRoughness.baseColorFactor = {1, 1, 1, 1};
  material.pbrMetallicRoughness.metallicFactor = 0;
  model.materials.push_back(material);

  tinygltf::Primitive primitive;
  primitive.attributes = {{"POSITION", 0}, {"NORMAL", 1}};
  primitive.indices = 2;
  primitive.material = 0;
  primitive.mode = TINYGLTF_MODE_TRIANGLES;
  tinygltf::Mesh mesh;
  mesh.name = "sphere";
  mesh.primitives.push_back(primitive);
  model.meshes.push_back(mesh);
  tinygltf::Node node;
  node.name = "sphere";
  node.mesh = 0;
  model.nodes.push_back(node);
  tinygltf::Scene scene;
  scene.nodes = {0};
  model.scenes.push_back(scene);
  model.defaultScene = 0;

  tinygltf::TinyGLTF writer;
  if (!writer.WriteGltfSceneToFile(&model, argv[1], true, true, false, true)) {
    std::cerr << "sphere_glb: cannot write " << argv[1] << "\n";
    return 1;
  }
  std::cout << "sphere_glb: wrote " << argv[1] << ": radius " << radius << " about (" << centre[0]
            << ", " << centre[1] << ", " << centre[2] << ") in glTF's axes (vertices at "
            << vertex_radius << "), " << position.count << " vertices, " << indices.size() / 3
            << " triangles\n";
  return 0;
}
