// glTF export, second half: the asset file of a GltfAnimation (gltf_animation.hpp),
// with tinygltf. docs/gltf.md has the mapping.
//
// The asset's default scene has a root node for each object, named after it (`object`
// for a key file alone), and `camera`, a perspective camera (yfov, aspectRatio = width
// / height, znear, zfar). An object's node holds the default glider (the template's
// shapes and colours as triangles and PBR materials, fitting the object's radius), or
// the root nodes of its model's scene (`mesh FILE` or --gltf-mesh). Every node stands at
// the first frame's pose, and one animation, the first, moves them.
//
// Shared: objects of one radius share one glider mesh, and every glider one set of
// materials; objects of one model share its meshes, materials and buffers, each with
// nodes of its own (copies of the model's, its skins and its own animations' channels
// with them).
#pragma once

#include <deque>
#include <memory>
#include <optional>
#include <string>

#include "keyframe/base/atomic_write.hpp"
#include "keyframe/gltf/gltf_animation.hpp"
#include "keyframe/load/planned_animation.hpp"

namespace keyframe {

struct GltfMesh;  // input/gltf_mesh.hpp, which speaks tinygltf

enum class GltfFormat {
  binary,  // .glb: one file
  text,    // .gltf: JSON, with its buffer in a .bin beside it
};

// The format a path's extension asks for (.glb or .gltf, in any case); nothing for
// any other.
std::optional<GltfFormat> gltf_format(const std::string& path);

// The buffer file of a .gltf: the same name with .bin for its extension.
std::string gltf_buffer_path(const std::string& gltf_path);

// What GltfFile refuses in the objects' models, for --check, which opens no file: an
// asset (or its .bin) over a file of a model, a second model with an extension the asset
// cannot keep. Throws GltfError.
void check_gltf_models(const std::string& path, GltfFormat format,
                       const std::deque<PlannedObject>& objects);

// One asset file, opened before the run makes any frame so that every error it can
// have (a path that cannot be written, one over a file of the --gltf-mesh model) stops
// the run first; like every output, it replaces the old file only when whole
// (base/atomic_write.hpp's StagedFile), and keeps it, with its time, when unchanged.
class GltfFile {
 public:
  // `objects`: the plan's, each shown by its `mesh` (input/gltf_mesh.hpp), or by the
  // glider at its radius. Throws GltfError, naming the file, on any failure: among
  // them a second model that uses an extension the asset could not keep (one that
  // names a light, a texture or a buffer by its index, which merging moves).
  GltfFile(const std::string& path, GltfFormat format, const std::deque<PlannedObject>& objects);
  ~GltfFile();
  GltfFile(const GltfFile&) = delete;
  GltfFile& operator=(const GltfFile&) = delete;

  // Consumes the animation, whose objects are the constructor's, in order: each
  // channel's data is released once it is in the asset's buffer (a million frames are
  // 40 MB of it).
  WriteResult write(GltfAnimation animation);

 private:
  struct Model;
  std::string path_;
  GltfFormat format_;
  std::unique_ptr<Model> model_;  // keeps tiny_gltf.h out of this header
};

}  // namespace keyframe
