// --gltf-mesh as triangles in POV-Ray's axes, for the viewer.
#include "keyframe/gltf/gltf_mesh_parts.hpp"

#include <tiny_gltf.h>

#include <algorithm>
#include <array>
#include <cstdint>
#include <cstring>

#include "keyframe/gltf/gltf_animation.hpp"

namespace keyframe {

namespace {

// A column-major 4x4 matrix, as glTF writes node.matrix.
using Matrix = std::array<double, 16>;

constexpr Matrix kIdentity = {1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1};

Matrix multiply(const Matrix& a, const Matrix& b) {
  Matrix m{};
  for (int c = 0; c < 4; ++c) {
    for (int r = 0; r < 4; ++r) {
      double sum = 0;
      for (int k = 0; k < 4; ++k) sum += a[k * 4 + r] * b[c * 4 + k];
      m[c * 4 + r] = sum;
    }
  }
  return m;
}

// The node's local transform: its matrix, or T * R * S.
Matrix local_transform(const tinygltf::Node& node) {
  if (node.matrix.size() == 16) {
    Matrix m;
    for (int i = 0; i < 16; ++i) m[i] = node.matrix[i];
    return m;
  }
  Matrix t = kIdentity, r = kIdentity, s = kIdentity;
  if (node.translation.size() == 3) {
    for (int i = 0; i < 3; ++i) t[12 + i] = node.translation[i];
  }
  if (node.rotation.size() == 4) {
    const Quat q =
        normalized(Quat{node.rotation[3], node.rotation[0], node.rotation[1], node.rotation[2]});
    const Mat3 m = rotation_matrix(q);
    for (int c = 0; c < 3; ++c) {
      const Vec3 column = m.column(c);
      r[c * 4 + 0] = column.x;
      r[c * 4 + 1] = column.y;
      r[c * 4 + 2] = column.z;
    }
  }
  if (node.scale.size() == 3) {
    for (int i = 0; i < 3; ++i) s[i * 5] = node.scale[i];
  }
  return multiply(t, multiply(r, s));
}

Vec3 transform_point(const Matrix& m, Vec3 p) {
  return {m[0] * p.x + m[4] * p.y + m[8] * p.z + m[12],
          m[1] * p.x + m[5] * p.y + m[9] * p.z + m[13],
          m[2] * p.x + m[6] * p.y + m[10] * p.z + m[14]};
}

// Normals go through the inverse transpose; its cofactor matrix points the same way.
Vec3 transform_normal(const Matrix& m, Vec3 n) {
  const Vec3 a{m[0], m[1], m[2]}, b{m[4], m[5], m[6]}, c{m[8], m[9], m[10]};
  const Vec3 ca = cross(b, c), cb = cross(c, a), cc = cross(a, b);
  const Vec3 out = ca * n.x + cb * n.y + cc * n.z;
  const double determinant = dot(a, ca);
  return normalized(determinant < 0 ? out * -1.0 : out);
}

// The accessor's elements as doubles, `components` each (normalised integers scaled).
std::vector<double> read_accessor(const tinygltf::Model& model, int index, int components,
                                  const std::string& path) {
  const auto bad = [&](const std::string& why) {
    return GltfError("--gltf-mesh: '" + path + "': accessor " + std::to_string(index) + " " + why);
  };
  if (index < 0 || static_cast<std::size_t>(index) >= model.accessors.size()) {
    throw bad("does not exist");
  }
  const tinygltf::Accessor& accessor = model.accessors[static_cast<std::size_t>(index)];
  if (tinygltf::GetNumComponentsInType(static_cast<std::uint32_t>(accessor.type)) != components) {
    throw bad("has the wrong type");
  }
  std::vector<double> values(accessor.count * static_cast<std::size_t>(components), 0.0);
  if (accessor.bufferView < 0) return values;  // all zeros (sparse accessors are not read)
  if (static_cast<std::size_t>(accessor.bufferView) >= model.bufferViews.size()) {
    throw bad("names a buffer view that does not exist");
  }
  const tinygltf::BufferView& view =
      model.bufferViews[static_cast<std::size_t>(accessor.bufferView)];
  if (view.buffer < 0 || static_cast<std::size_t>(view.buffer) >= model.buffers.size()) {
    throw bad("names a buffer that does not exist");
  }
  const std::vector<unsigned char>& data =
      model.buffers[static_cast<std::size_t>(view.buffer)].data;
  const int component_size =
      tinygltf::GetComponentSizeInBytes(static_cast<std::uint32_t>(accessor.componentType));
  if (component_size <= 0) throw bad("has an unknown component type");
  const std::size_t element = static_cast<std::size_t>(component_size * components);
  const std::size_t stride = view.byteStride > 0 ? view.byteStride : element;
  const std::size_t begin = view.byteOffset + accessor.byteOffset;
  if (accessor.count > 0 &&
      (begin + stride * (accessor.count - 1) + element > data.size() ||
       begin + stride * (accessor.count - 1) + element > view.byteOffset + view.byteLength)) {
    throw bad("reaches past its buffer");
  }
  for (std::size_t i = 0; i < accessor.count; ++i) {
    const unsigned char* at = data.data() + begin + i * stride;
    for (int c = 0; c < components; ++c) {
      const unsigned char* p = at + c * component_size;
      double v = 0;
      switch (accessor.componentType) {
        case TINYGLTF_COMPONENT_TYPE_FLOAT: {
          float f;
          std::memcpy(&f, p, 4);
          v = f;
          break;
        }
        case TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE:
          v = *p;
          if (accessor.normalized) v /= 255.0;
          break;
        case TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT: {
          std::uint16_t u;
          std::memcpy(&u, p, 2);
          v = accessor.normalized ? u / 65535.0 : u;
          break;
        }
        case TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT: {
          std::uint32_t u;
          std::memcpy(&u, p, 4);
          v = u;
          break;
        }
        case TINYGLTF_COMPONENT_TYPE_BYTE: {
          std::int8_t s;
          std::memcpy(&s, p, 1);
          v = accessor.normalized ? std::max(s / 127.0, -1.0) : s;
          break;
        }
        case TINYGLTF_COMPONENT_TYPE_SHORT: {
          std::int16_t s;
          std::memcpy(&s, p, 2);
          v = accessor.normalized ? std::max(s / 32767.0, -1.0) : s;
          break;
        }
        default:
          throw bad("has a component type positions cannot have");
      }
      values[i * static_cast<std::size_t>(components) + static_cast<std::size_t>(c)] = v;
    }
  }
  return values;
}

void add_primitive(const tinygltf::Model& model, const tinygltf::Primitive& primitive,
                   const Matrix& transform, const std::string& path, const std::string& name,
                   std::vector<MeshPart>& parts) {
  if (primitive.mode != -1 && primitive.mode != TINYGLTF_MODE_TRIANGLES) return;  // lines, points
  const auto position = primitive.attributes.find("POSITION");
  if (position == primitive.attributes.end()) return;
  const std::vector<double> xyz = read_accessor(model, position->second, 3, path);
  const std::size_t vertices = xyz.size() / 3;
  std::vector<double> normals;
  if (const auto normal = primitive.attributes.find("NORMAL");
      normal != primitive.attributes.end()) {
    normals = read_accessor(model, normal->second, 3, path);
    if (normals.size() != xyz.size()) normals.clear();
  }
  std::vector<std::uint32_t> indices;
  if (primitive.indices >= 0) {
    for (double i : read_accessor(model, primitive.indices, 1, path)) {
      if (i >= static_cast<double>(vertices)) {
        throw GltfError("--gltf-mesh: '" + path + "': an index is past the last vertex");
      }
      indices.push_back(static_cast<std::uint32_t>(i));
    }
  } else {
    for (std::size_t i = 0; i < vertices; ++i) indices.push_back(static_cast<std::uint32_t>(i));
  }
  indices.resize(indices.size() / 3 * 3);

  MeshPart part;
  part.name = name;
  part.colour = {1, 1, 1};
  part.roughness = 0.5;
  if (primitive.material >= 0 &&
      static_cast<std::size_t>(primitive.material) < model.materials.size()) {
    const tinygltf::PbrMetallicRoughness& pbr =
        model.materials[static_cast<std::size_t>(primitive.material)].pbrMetallicRoughness;
    if (pbr.baseColorFactor.size() >= 3) {
      part.colour = {pbr.baseColorFactor[0], pbr.baseColorFactor[1], pbr.baseColorFactor[2]};
    }
    part.roughness = pbr.roughnessFactor;
  }
  // glTF to POV-Ray: z -> -z, after the node's own transform.
  const auto mirror = [](Vec3 v) { return Vec3{v.x, v.y, -v.z}; };
  const auto vertex = [&](std::size_t i) {
    return Vec3{xyz[3 * i], xyz[3 * i + 1], xyz[3 * i + 2]};
  };
  if (normals.empty()) {
    // Each triangle its own vertices and its face's normal.
    for (std::size_t t = 0; t < indices.size(); t += 3) {
      const Vec3 a = mirror(transform_point(transform, vertex(indices[t])));
      const Vec3 b = mirror(transform_point(transform, vertex(indices[t + 1])));
      const Vec3 c = mirror(transform_point(transform, vertex(indices[t + 2])));
      Vec3 n = cross(c - a, b - a);  // the mirrored triangle, wound (a, c, b)
      n = length(n) > 0 ? normalized(n) : Vec3{0, 1, 0};
      for (Vec3 p : {a, c, b}) {
        part.positions.push_back(p);
        part.normals.push_back(n);
        part.indices.push_back(static_cast<std::uint32_t>(part.positions.size() - 1));
      }
    }
  } else {
    for (std::size_t i = 0; i < vertices; ++i) {
      part.positions.push_back(mirror(transform_point(transform, vertex(i))));
      part.normals.push_back(mirror(transform_normal(
          transform, Vec3{normals[3 * i], normals[3 * i + 1], normals[3 * i + 2]})));
    }
    for (std::size_t t = 0; t < indices.size(); t += 3) {
      part.indices.insert(part.indices.end(), {indices[t], indices[t + 2], indices[t + 1]});
    }
  }
  if (!part.indices.empty()) parts.push_back(std::move(part));
}

void add_node(const tinygltf::Model& model, int index, const Matrix& parent,
              const std::string& path, std::vector<MeshPart>& parts) {
  const tinygltf::Node& node = model.nodes[static_cast<std::size_t>(index)];
  const Matrix transform = multiply(parent, local_transform(node));
  if (node.mesh >= 0) {
    const tinygltf::Mesh& mesh = model.meshes[static_cast<std::size_t>(node.mesh)];
    for (const tinygltf::Primitive& primitive : mesh.primitives) {
      add_primitive(model, primitive, transform, path, mesh.name, parts);
    }
  }
  for (int child : node.children) add_node(model, child, transform, path, parts);
}

}  // namespace

std::vector<MeshPart> gltf_mesh_parts(const GltfMesh& mesh) {
  const std::string& path = mesh.path;
  std::vector<MeshPart> parts;
  for (int root : mesh.roots) add_node(mesh.model, root, kIdentity, path, parts);
  if (parts.empty()) throw GltfError("--gltf-mesh: '" + path + "' has no triangles in its scene");
  return parts;
}

}  // namespace keyframe
