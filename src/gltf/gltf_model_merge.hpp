// Several models in one asset (gltf_model.cpp): a second model appended to the first
// with every index it holds moved, and a model's nodes instanced again for one more
// object.
#pragma once

#include <tiny_gltf.h>

#include <optional>
#include <string>
#include <vector>

namespace keyframe::internal {

// The first extension `model` uses that append_model() cannot keep: one whose objects
// may name a light, a texture, an image, a buffer or a buffer view by its index, which
// appending moves and only the core glTF fields are moved for. Nothing when every
// extension it uses is one of those known to name none.
std::optional<std::string> unmovable_extension(const tinygltf::Model& model);

// Appends `from` to `into`: every array after `into`'s own, and every index in `from`'s
// core glTF fields (buffers, buffer views, accessors, images, samplers, textures,
// materials, meshes, nodes, skins, cameras, animations) moved with it; its scenes are
// left out, and its extensions used and required are added to `into`'s. Returns the
// index its first node now has.
int append_model(tinygltf::Model& into, tinygltf::Model from);

// Copies of the node trees under `roots`, for one more object of the same model: the
// meshes, cameras and materials shared, the skins they use copied with their joints
// among the copies, and every channel of the model's animations that moves one of the
// nodes copied once more for its copy, on the same sampler. Returns the copies of
// `roots`.
std::vector<int> instance_nodes(tinygltf::Model& model, const std::vector<int>& roots);

}  // namespace keyframe::internal
