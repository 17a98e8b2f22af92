// glTF export, second half: the asset file of a GltfAnimation (gltf_animation.hpp),
// with tinygltf. docs/gltf.md has the mapping.
//
// The asset's default scene has two root nodes: `object`, the default glider (the
// template's shapes and colours as triangles and PBR materials, fitting the object
// radius) or the root nodes of --gltf-mesh's scene, and `camera`, a perspective camera
// (yfov, aspectRatio = width / height, znear, zfar). Both stand at the first frame's
// pose, and one animation, the first, moves them.
#pragma once

#include <memory>
#include <optional>
#include <string>

#include "keyframe/base/atomic_write.hpp"
#include "keyframe/gltf/gltf_animation.hpp"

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

// One asset file, opened before the run makes any frame so that every error it can
// have (a path that cannot be written, one over a file of the --gltf-mesh model) stops
// the run first; like every output, it replaces the old file only when whole
// (base/atomic_write.hpp's StagedFile), and keeps it, with its time, when unchanged.
class GltfFile {
 public:
  // `mesh`: --gltf-mesh's model (input/gltf_mesh.hpp), or none for the glider at
  // `object_radius`. Throws GltfError, naming the file, on any failure.
  GltfFile(const std::string& path, GltfFormat format, const GltfMesh* mesh, double object_radius);
  ~GltfFile();
  GltfFile(const GltfFile&) = delete;
  GltfFile& operator=(const GltfFile&) = delete;

  // Consumes the animation: each channel's data is released once it is in the asset's
  // buffer (a million frames are 40 MB of it).
  WriteResult write(GltfAnimation animation);

 private:
  struct Model;
  std::string path_;
  GltfFormat format_;
  std::unique_ptr<Model> model_;  // keeps tiny_gltf.h out of this header
};

}  // namespace keyframe
