// glTF export: reading --gltf-mesh, the user's model (src/gltf_mesh_input.cpp), for
// gltf_writer.cpp. Internal: it speaks tinygltf, which no public header does.
#pragma once

#include <tiny_gltf.h>

#include <string>
#include <vector>

namespace keyframe::internal {

// Reads the model (a .glb or a .gltf, by its first bytes) with every buffer and image
// it refers to, and checks what tinygltf leaves unchecked and the asset builds on:
// glTF 2.x, every node, mesh and scene index in range, the nodes a forest, a mesh in
// its scene. Throws GltfError naming the file.
tinygltf::Model load_checked_mesh(const std::string& path);

// The root nodes of the model's default scene (of its first, when it names none; its
// nodes without a parent, when it has no scene).
std::vector<int> root_nodes(const tinygltf::Model& model);

// The files the model's buffers and images name (not data: URIs), as paths.
std::vector<std::string> resource_files(const tinygltf::Model& model,
                                        const std::string& model_path);

}  // namespace keyframe::internal
