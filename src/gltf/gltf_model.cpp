// glTF export, second half (a): the asset's model, built with tinygltf from the
// animation's channels and the object's mesh (the glider, or --gltf-mesh's model).
#include "gltf_model.hpp"

#include <algorithm>
#include <map>
#include <stdexcept>
#include <string>
#include <utility>

#include "gltf_model_merge.hpp"
#include "keyframe/gltf/glider_mesh.hpp"

namespace keyframe::internal {

namespace {

constexpr const char* kPointerExtension = "KHR_animation_pointer";

void pad_to_four(std::vector<unsigned char>& data) {
  while (data.size() % 4 != 0) data.push_back(0);
}

// One buffer for the whole asset: a .glb holds only one in its binary chunk, and a
// .gltf then has one .bin. Every buffer view moves with its data; each buffer starts
// on a multiple of 4 bytes, the widest component glTF has.
void merge_buffers(tinygltf::Model& model) {
  if (model.buffers.empty()) model.buffers.emplace_back();
  std::vector<std::size_t> offsets;
  tinygltf::Buffer merged;
  for (const tinygltf::Buffer& buffer : model.buffers) {
    pad_to_four(merged.data);
    offsets.push_back(merged.data.size());
    merged.data.insert(merged.data.end(), buffer.data.begin(), buffer.data.end());
  }
  for (tinygltf::BufferView& view : model.bufferViews) {
    view.byteOffset += offsets[static_cast<std::size_t>(view.buffer)];
    view.buffer = 0;
  }
  model.buffers = {std::move(merged)};
}

// Appends data to the asset's buffer, with a buffer view and an accessor over it.
class BufferBuilder {
 public:
  explicit BufferBuilder(tinygltf::Model& model) : model_(model) {}

  // `components` floats an element: 1 (SCALAR), 3 (VEC3) or 4 (VEC4).
  int floats(const std::vector<float>& values, int components, int target, bool bounds) {
    const int view = add_view(values.data(), values.size() * sizeof(float), target);
    tinygltf::Accessor accessor;
    accessor.bufferView = view;
    accessor.componentType = TINYGLTF_COMPONENT_TYPE_FLOAT;
    accessor.count = values.size() / static_cast<std::size_t>(components);
    accessor.type = components == 4   ? TINYGLTF_TYPE_VEC4
                    : components == 3 ? TINYGLTF_TYPE_VEC3
                                      : TINYGLTF_TYPE_SCALAR;
    if (bounds) {
      // glTF requires them for positions and for an animation's times.
      accessor.minValues.assign(values.begin(), values.begin() + components);
      accessor.maxValues = accessor.minValues;
      for (std::size_t i = 0; i < values.size(); ++i) {
        const std::size_t c = i % static_cast<std::size_t>(components);
        accessor.minValues[c] = std::min(accessor.minValues[c], static_cast<double>(values[i]));
        accessor.maxValues[c] = std::max(accessor.maxValues[c], static_cast<double>(values[i]));
      }
    }
    return add_accessor(accessor);
  }

  int vectors(const std::vector<Vec3>& points, bool bounds) {
    std::vector<float> values;
    values.reserve(points.size() * 3);
    for (Vec3 p : points) {
      const Vec3 g = to_gltf(p);
      values.insert(values.end(),
                    {static_cast<float>(g.x), static_cast<float>(g.y), static_cast<float>(g.z)});
    }
    return floats(values, 3, TINYGLTF_TARGET_ARRAY_BUFFER, bounds);
  }

  // Indices as 16-bit numbers when they fit, as most meshes' do.
  int indices(const std::vector<std::uint32_t>& indices, std::size_t vertex_count) {
    tinygltf::Accessor accessor;
    if (vertex_count <= 0xffff) {
      std::vector<std::uint16_t> narrow(indices.begin(), indices.end());
      accessor.bufferView =
          add_view(narrow.data(), narrow.size() * 2, TINYGLTF_TARGET_ELEMENT_ARRAY_BUFFER);
      accessor.componentType = TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT;
    } else {
      accessor.bufferView =
          add_view(indices.data(), indices.size() * 4, TINYGLTF_TARGET_ELEMENT_ARRAY_BUFFER);
      accessor.componentType = TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT;
    }
    accessor.count = indices.size();
    accessor.type = TINYGLTF_TYPE_SCALAR;
    return add_accessor(accessor);
  }

 private:
  int add_view(const void* bytes, std::size_t size, int target) {
    std::vector<unsigned char>& data = model_.buffers[0].data;
    pad_to_four(data);
    tinygltf::BufferView view;
    view.buffer = 0;
    view.byteOffset = data.size();
    view.byteLength = size;
    view.target = target;
    const auto* begin = static_cast<const unsigned char*>(bytes);
    data.insert(data.end(), begin, begin + size);
    model_.bufferViews.push_back(view);
    return static_cast<int>(model_.bufferViews.size() - 1);
  }

  int add_accessor(const tinygltf::Accessor& accessor) {
    model_.accessors.push_back(accessor);
    return static_cast<int>(model_.accessors.size() - 1);
  }

  tinygltf::Model& model_;
};

// The glider, mirrored into glTF's axes: positions and normals by z -> -z, and every
// triangle wound the other way, since a mirror turns the front of a face to its back.
// `materials`: the first of the gliders' materials, or -1 to add them (after them,
// in the glider's order of parts).
int add_glider(tinygltf::Model& model, BufferBuilder& buffer, double radius, int& materials) {
  const bool new_materials = materials < 0;
  if (new_materials) materials = static_cast<int>(model.materials.size());
  tinygltf::Mesh mesh;
  mesh.name = "glider";
  int material = materials;
  for (MeshPart& part : glider_mesh(radius)) {
    for (std::size_t i = 0; i < part.indices.size(); i += 3) {
      std::swap(part.indices[i + 1], part.indices[i + 2]);
    }
    if (new_materials) {
      tinygltf::Material m;
      m.name = "glider " + part.name;
      m.pbrMetallicRoughness.baseColorFactor = {part.colour.x, part.colour.y, part.colour.z, 1.0};
      m.pbrMetallicRoughness.metallicFactor = 0;
      m.pbrMetallicRoughness.roughnessFactor = part.roughness;
      model.materials.push_back(m);
    }
    tinygltf::Primitive primitive;
    primitive.mode = TINYGLTF_MODE_TRIANGLES;
    primitive.material = material++;
    primitive.attributes["POSITION"] = buffer.vectors(part.positions, true);
    primitive.attributes["NORMAL"] = buffer.vectors(part.normals, false);
    primitive.indices = buffer.indices(part.indices, part.positions.size());
    mesh.primitives.push_back(primitive);
  }
  model.meshes.push_back(mesh);
  return static_cast<int>(model.meshes.size() - 1);
}

// A channel's first value: what its node shows without the animation.
std::vector<double> first_value(const GltfChannel& channel) {
  const std::size_t start = channel.interpolation == GltfInterpolation::cubic_spline
                                ? static_cast<std::size_t>(channel.width)  // after the in-tangent
                                : 0;
  return {channel.values.begin() + static_cast<std::ptrdiff_t>(start),
          channel.values.begin() + static_cast<std::ptrdiff_t>(start) + channel.width};
}

// The animation's samplers: channels with the same times (every baked one has the
// frames') share one input accessor.
struct SamplerInputs {
  std::vector<std::pair<std::vector<float>, int>> known;  // times, accessor

  int accessor(BufferBuilder& buffer, std::vector<float>& times) {
    for (const auto& [seen, index] : known) {
      if (seen == times) return index;
    }
    const int index = buffer.floats(times, 1, 0, true);
    known.emplace_back(std::move(times), index);
    return index;
  }
};

// `node` -1: `path` is a KHR_animation_pointer pointer. The channel's data is released
// once copied.
void add_channel(tinygltf::Animation& animation, BufferBuilder& buffer, SamplerInputs& inputs,
                 GltfChannel& channel, int node, const std::string& path) {
  tinygltf::AnimationSampler sampler;
  sampler.input = inputs.accessor(buffer, channel.times);
  sampler.output = buffer.floats(channel.values, channel.width, 0, false);
  sampler.interpolation =
      channel.interpolation == GltfInterpolation::cubic_spline ? "CUBICSPLINE" : "LINEAR";
  animation.samplers.push_back(sampler);
  std::vector<float>().swap(channel.times);
  std::vector<float>().swap(channel.values);

  tinygltf::AnimationChannel target;
  target.sampler = static_cast<int>(animation.samplers.size() - 1);
  if (node >= 0) {
    target.target_node = node;
    target.target_path = path;
  } else {
    target.target_path = "pointer";
    tinygltf::Value::Object pointer;
    pointer["pointer"] = tinygltf::Value(path);
    target.target_extensions[kPointerExtension] = tinygltf::Value(pointer);
  }
  animation.channels.push_back(target);
}

// The objects' nodes, standing at their first frames' poses, not yet in the model:
// each over its model's roots (the first object of a model over the model's own nodes,
// every later one over copies of them) or over a glider of its radius.
std::vector<tinygltf::Node> object_nodes(tinygltf::Model& model, BufferBuilder& buffer,
                                         const std::vector<std::vector<int>>& roots,
                                         const std::vector<ObjectShape>& shapes,
                                         const std::vector<GltfObjectChannels>& channels) {
  std::vector<tinygltf::Node> nodes;
  std::vector<bool> model_used(roots.size(), false);
  std::map<double, int> gliders;  // radius -> mesh
  int glider_materials = -1;
  for (std::size_t i = 0; i < shapes.size(); ++i) {
    const ObjectShape& shape = shapes[i];
    tinygltf::Node node;
    node.name = channels[i].name;
    if (shape.model < 0) {
      auto glider = gliders.find(shape.radius);
      if (glider == gliders.end()) {
        glider =
            gliders.emplace(shape.radius, add_glider(model, buffer, shape.radius, glider_materials))
                .first;
      }
      node.mesh = glider->second;
    } else {
      const auto m = static_cast<std::size_t>(shape.model);
      node.children = model_used[m] ? instance_nodes(model, roots[m]) : roots[m];
      model_used[m] = true;
    }
    node.translation = first_value(channels[i].translation);
    node.rotation = first_value(channels[i].rotation);
    nodes.push_back(std::move(node));
  }
  return nodes;
}

}  // namespace

tinygltf::Model build_gltf_model(std::vector<SourceModel> models,
                                 const std::vector<ObjectShape>& shapes, GltfAnimation& animation) {
  if (shapes.size() != animation.objects.size()) {
    throw std::logic_error("the glTF asset's objects are not its animation's");
  }
  tinygltf::Model model;
  std::vector<std::vector<int>> roots;
  for (std::size_t m = 0; m < models.size(); ++m) {
    std::vector<int> r = std::move(models[m].roots);
    if (m == 0) {
      model = std::move(models[m].model);
    } else {
      const int first_node = append_model(model, std::move(models[m].model));
      for (int& root : r) root += first_node;
    }
    roots.push_back(std::move(r));
  }
  merge_buffers(model);
  BufferBuilder buffer(model);
  std::vector<tinygltf::Node> objects =
      object_nodes(model, buffer, roots, shapes, animation.objects);

  tinygltf::Camera lens;
  lens.name = "camera";
  lens.type = "perspective";
  lens.perspective.yfov = animation.yfov;
  lens.perspective.aspectRatio = animation.aspect;
  lens.perspective.znear = animation.znear;
  lens.perspective.zfar = animation.zfar;
  model.cameras.push_back(lens);
  tinygltf::Node camera;
  camera.name = "camera";
  camera.camera = static_cast<int>(model.cameras.size() - 1);
  camera.translation = first_value(animation.camera_translation);
  camera.rotation = first_value(animation.camera_rotation);

  // The asset's one scene: a model's other scenes could hold its nodes as roots too,
  // which glTF forbids once they are an object's children.
  tinygltf::Scene scene;
  scene.name = "keyframe";
  for (tinygltf::Node& object : objects) {
    scene.nodes.push_back(static_cast<int>(model.nodes.size()));
    model.nodes.push_back(std::move(object));
  }
  model.nodes.push_back(camera);
  const int camera_node = static_cast<int>(model.nodes.size() - 1);
  scene.nodes.push_back(camera_node);
  model.scenes = {scene};
  model.defaultScene = 0;

  tinygltf::Animation motion;
  motion.name = "keyframe";
  SamplerInputs inputs;
  for (std::size_t i = 0; i < animation.objects.size(); ++i) {
    GltfObjectChannels& object = animation.objects[i];
    add_channel(motion, buffer, inputs, object.translation, scene.nodes[i], "translation");
    add_channel(motion, buffer, inputs, object.rotation, scene.nodes[i], "rotation");
  }
  add_channel(motion, buffer, inputs, animation.camera_translation, camera_node, "translation");
  add_channel(motion, buffer, inputs, animation.camera_rotation, camera_node, "rotation");
  if (animation.camera_yfov) {
    add_channel(motion, buffer, inputs, *animation.camera_yfov, -1,
                "/cameras/" + std::to_string(camera.camera) + "/perspective/yfov");
    // Used, not required: a viewer without it shows the first frame's lens.
    auto& used = model.extensionsUsed;
    if (std::find(used.begin(), used.end(), kPointerExtension) == used.end()) {
      used.push_back(kPointerExtension);
    }
  }
  // Ours first: the animation a viewer plays when it plays one; the models' own (a
  // propeller, say) follow it.
  model.animations.insert(model.animations.begin(), motion);
  model.asset.version = "2.0";
  model.asset.generator = "keyframe";
  model.asset.minVersion.clear();
  return model;
}

}  // namespace keyframe::internal
