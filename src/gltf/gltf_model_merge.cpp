// Several models in one asset: appending one to another, and instancing a model's nodes.
#include "gltf_model_merge.hpp"

#include <algorithm>
#include <map>
#include <utility>

namespace keyframe::internal {

namespace {

// Extensions whose objects hold numbers and flags, never an index into the asset.
const char* const kIndexFreeExtensions[] = {
    "KHR_materials_emissive_strength", "KHR_materials_ior",     "KHR_materials_unlit",
    "KHR_materials_dispersion",        "KHR_mesh_quantization", "KHR_texture_transform",
};

// An index moved by `offset`; -1 (none) stays none.
void move(int& index, int offset) {
  if (index >= 0) index += offset;
}

template <class T>
int append_all(std::vector<T>& into, std::vector<T>& from) {
  const int first = static_cast<int>(into.size());
  into.insert(into.end(), std::make_move_iterator(from.begin()),
              std::make_move_iterator(from.end()));
  from.clear();
  return first;
}

void add_names(std::vector<std::string>& into, const std::vector<std::string>& from) {
  for (const std::string& name : from) {
    if (std::find(into.begin(), into.end(), name) == into.end()) into.push_back(name);
  }
}

// The first indices of `from`'s arrays once appended.
struct Offsets {
  int buffer, view, accessor, image, sampler, texture, material, mesh, node, skin, camera;
};

void move_materials(std::vector<tinygltf::Material>& materials, const Offsets& at) {
  for (tinygltf::Material& m : materials) {
    move(m.pbrMetallicRoughness.baseColorTexture.index, at.texture);
    move(m.pbrMetallicRoughness.metallicRoughnessTexture.index, at.texture);
    move(m.normalTexture.index, at.texture);
    move(m.occlusionTexture.index, at.texture);
    move(m.emissiveTexture.index, at.texture);
  }
}

void move_meshes(std::vector<tinygltf::Mesh>& meshes, const Offsets& at) {
  for (tinygltf::Mesh& mesh : meshes) {
    for (tinygltf::Primitive& p : mesh.primitives) {
      for (auto& [name, accessor] : p.attributes) move(accessor, at.accessor);
      for (auto& target : p.targets) {
        for (auto& [name, accessor] : target) move(accessor, at.accessor);
      }
      move(p.indices, at.accessor);
      move(p.material, at.material);
    }
  }
}

void move_nodes(tinygltf::Model& from, const Offsets& at) {
  for (tinygltf::Node& node : from.nodes) {
    move(node.camera, at.camera);
    move(node.mesh, at.mesh);
    move(node.skin, at.skin);
    for (int& child : node.children) move(child, at.node);
  }
  for (tinygltf::Skin& skin : from.skins) {
    move(skin.inverseBindMatrices, at.accessor);
    move(skin.skeleton, at.node);
    for (int& joint : skin.joints) move(joint, at.node);
  }
  for (tinygltf::Animation& animation : from.animations) {
    for (tinygltf::AnimationSampler& s : animation.samplers) {
      move(s.input, at.accessor);
      move(s.output, at.accessor);
    }
    for (tinygltf::AnimationChannel& c : animation.channels) move(c.target_node, at.node);
  }
}

}  // namespace

std::optional<std::string> unmovable_extension(const tinygltf::Model& model) {
  for (const std::string& name : model.extensionsUsed) {
    if (std::find(std::begin(kIndexFreeExtensions), std::end(kIndexFreeExtensions), name) ==
        std::end(kIndexFreeExtensions)) {
      return name;
    }
  }
  return std::nullopt;
}

int append_model(tinygltf::Model& into, tinygltf::Model from) {
  const auto size = [](const auto& v) { return static_cast<int>(v.size()); };
  const Offsets at{size(into.buffers),   size(into.bufferViews), size(into.accessors),
                   size(into.images),    size(into.samplers),    size(into.textures),
                   size(into.materials), size(into.meshes),      size(into.nodes),
                   size(into.skins),     size(into.cameras)};
  for (tinygltf::BufferView& view : from.bufferViews) move(view.buffer, at.buffer);
  for (tinygltf::Accessor& a : from.accessors) {
    move(a.bufferView, at.view);
    if (a.sparse.isSparse) {
      move(a.sparse.indices.bufferView, at.view);
      move(a.sparse.values.bufferView, at.view);
    }
  }
  for (tinygltf::Image& image : from.images) move(image.bufferView, at.view);
  for (tinygltf::Texture& texture : from.textures) {
    move(texture.sampler, at.sampler);
    move(texture.source, at.image);
  }
  move_materials(from.materials, at);
  move_meshes(from.meshes, at);
  move_nodes(from, at);
  append_all(into.buffers, from.buffers);
  append_all(into.bufferViews, from.bufferViews);
  append_all(into.accessors, from.accessors);
  append_all(into.images, from.images);
  append_all(into.samplers, from.samplers);
  append_all(into.textures, from.textures);
  append_all(into.materials, from.materials);
  append_all(into.meshes, from.meshes);
  append_all(into.nodes, from.nodes);
  append_all(into.skins, from.skins);
  append_all(into.cameras, from.cameras);
  append_all(into.animations, from.animations);
  add_names(into.extensionsUsed, from.extensionsUsed);
  add_names(into.extensionsRequired, from.extensionsRequired);
  return at.node;
}

std::vector<int> instance_nodes(tinygltf::Model& model, const std::vector<int>& roots) {
  std::map<int, int> copies;  // node -> its copy
  // Every node under the roots (a forest: input/gltf_mesh.cpp checked it), copied
  // first, and then every copy's children renamed to their copies.
  std::vector<int> order(roots);
  for (std::size_t i = 0; i < order.size(); ++i) {
    const std::vector<int>& children = model.nodes[static_cast<std::size_t>(order[i])].children;
    order.insert(order.end(), children.begin(), children.end());
  }
  for (int n : order) {
    copies[n] = static_cast<int>(model.nodes.size());
    tinygltf::Node copy = model.nodes[static_cast<std::size_t>(n)];
    model.nodes.push_back(std::move(copy));
  }
  const auto copy_of = [&](int n) {
    const auto found = copies.find(n);
    return found == copies.end() ? n : found->second;
  };
  std::map<int, int> skins;  // skin -> its copy
  for (const auto& [original, copy] : copies) {
    tinygltf::Node& node = model.nodes[static_cast<std::size_t>(copy)];
    for (int& child : node.children) child = copy_of(child);
    if (node.skin < 0) continue;
    if (!skins.count(node.skin)) {
      tinygltf::Skin skin = model.skins[static_cast<std::size_t>(node.skin)];
      for (int& joint : skin.joints) joint = copy_of(joint);
      if (skin.skeleton >= 0) skin.skeleton = copy_of(skin.skeleton);
      skins[node.skin] = static_cast<int>(model.skins.size());
      model.skins.push_back(std::move(skin));
    }
    node.skin = skins[node.skin];
  }
  for (tinygltf::Animation& animation : model.animations) {
    const std::size_t count = animation.channels.size();
    for (std::size_t c = 0; c < count; ++c) {
      if (!copies.count(animation.channels[c].target_node)) continue;
      tinygltf::AnimationChannel channel = animation.channels[c];
      channel.target_node = copies[channel.target_node];
      animation.channels.push_back(std::move(channel));
    }
  }
  std::vector<int> copied_roots;
  for (int root : roots) copied_roots.push_back(copies[root]);
  return copied_roots;
}

}  // namespace keyframe::internal
