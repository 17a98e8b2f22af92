// A --gltf-mesh model as triangles, for a consumer that draws it itself (the viewer):
// the same model the glTF asset carries, in the POV-Ray axes the rest of keyframe uses.
#pragma once

#include <vector>

#include "keyframe/gltf/glider_mesh.hpp"
#include "keyframe/input/gltf_mesh.hpp"

namespace keyframe {

// The model (read and checked by the loader, input/gltf_mesh.hpp) with its default
// scene flattened: every triangle primitive of every node, its node's
// transforms applied, mirrored z -> -z into POV-Ray's axes as the asset's object node
// mirrors the object (docs/gltf.md), wound so that cross(b - a, c - a) points out in
// those axes. A part a primitive, its colour the material's base colour factor (linear
// RGB; white without a material); normals from the file, or each triangle's own.
// Throws GltfError, naming the file, for an accessor it cannot read or a scene with no
// triangles.
std::vector<MeshPart> gltf_mesh_parts(const GltfMesh& mesh);

}  // namespace keyframe
