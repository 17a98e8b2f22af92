// The glTF asset's model, before it is serialised (gltf_writer.cpp).
#pragma once

#include <tiny_gltf.h>

#include <vector>

#include "keyframe/gltf/gltf_animation.hpp"

namespace keyframe::internal {

// A model the asset shows objects by (`mesh FILE` or --gltf-mesh's), with its scene's
// root nodes.
struct SourceModel {
  tinygltf::Model model;
  std::vector<int> roots;
};

// What shows one object: one of the models, or the glider at its radius.
struct ObjectShape {
  int model = -1;  // an index into the models; -1: the glider
  double radius = 1;
};

// The asset: the first model as it is, every other appended to it (gltf_model_merge.hpp),
// a node for each object of `shapes` (named as `animation.objects`, in their order)
// over its model's root nodes or the glider, a `camera` node, one scene holding them,
// and the animation moving them first among the models' animations. Each channel's data
// is released once it is in the buffer.
tinygltf::Model build_gltf_model(std::vector<SourceModel> models,
                                 const std::vector<ObjectShape>& shapes, GltfAnimation& animation);

}  // namespace keyframe::internal
