// The glTF asset's model, before it is serialised (gltf_writer.cpp).
#pragma once

#include <tiny_gltf.h>

#include <vector>

#include "keyframe/gltf/gltf_animation.hpp"

namespace keyframe::internal {

// The asset: `model` (--gltf-mesh's, with its scene's root nodes `roots`; or empty,
// for the glider at `object_radius`) under an `object` node, a `camera` node, one scene
// holding both, and the animation moving them first among the model's animations. Each
// channel's data is released once it is in the buffer.
tinygltf::Model build_gltf_model(tinygltf::Model model, const std::vector<int>& roots,
                                 double object_radius, GltfAnimation& animation);

}  // namespace keyframe::internal
