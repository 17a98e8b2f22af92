// --gltf-mesh, the user's model, read and checked: what the glTF asset
// (gltf/gltf_writer.hpp) and the viewer's triangles (gltf/gltf_mesh_parts.hpp) build
// on. The one public header that speaks tinygltf: the plan holds a GltfMesh by pointer
// (load/planned_animation.hpp), so only the stages that use the model include it.
#pragma once

#include <tiny_gltf.h>

#include <stdexcept>
#include <string>
#include <vector>

namespace keyframe {

// A model that cannot be read, or is not one the asset can build on. The message names
// the file; the loader puts the option ("--gltf-mesh: ") before it.
struct GltfMeshError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

struct GltfMesh {
  std::string path;  // as given, for messages
  tinygltf::Model model;
  // The root nodes of its default scene (of its first, when it names none; its nodes
  // without a parent, when it has no scene).
  std::vector<int> roots;
  // The files its buffers and images name (not data: URIs), as paths: inputs too,
  // which the asset must not overwrite.
  std::vector<std::string> resource_files;
};

// Reads the model (a .glb or a .gltf, by its first bytes, not its name) with every
// buffer and image it refers to, and checks what tinygltf leaves unchecked and the
// asset builds on: glTF 2.x, every node, mesh and scene index in range, the nodes a
// forest, a mesh in its scene. Throws GltfMeshError.
GltfMesh read_gltf_mesh(const std::string& path);

}  // namespace keyframe
