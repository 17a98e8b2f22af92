// --gltf-mesh read and checked (input/gltf_mesh.hpp): the model, its scene's roots, the
// files it names, and each way a file is refused, naming it.
#include <gtest/gtest.h>

#include <fstream>
#include <string>

#include "keyframe/input/gltf_mesh.hpp"
#include "temp_folder.hpp"

namespace keyframe {
namespace {

using GltfMeshInput = test::TempFolderTest;

// Its message, or "no error".
std::string error_reading(const std::string& file) {
  try {
    read_gltf_mesh(file);
  } catch (const GltfMeshError& e) {
    return e.what();
  }
  return "no error";
}

// One triangle, its positions in a .bin beside it whose name needs percent-encoding.
TEST_F(GltfMeshInput, ReadsTheModelItsRootsAndTheFilesItNames) {
  std::ofstream bin(path("tri angle.bin"), std::ios::binary);
  const float positions[9] = {0, 0, 0, 1, 0, 0, 0, 1, 0};
  bin.write(reinterpret_cast<const char*>(positions), sizeof positions);
  bin.close();
  std::ofstream(path("tri.gltf")) << R"({"asset": {"version": "2.0"},
 "buffers": [{"uri": "tri%20angle.bin", "byteLength": 36}],
 "bufferViews": [{"buffer": 0, "byteLength": 36}],
 "accessors": [{"bufferView": 0, "componentType": 5126, "count": 3, "type": "VEC3",
                "min": [0, 0, 0], "max": [1, 1, 0]}],
 "meshes": [{"primitives": [{"attributes": {"POSITION": 0}}]}],
 "nodes": [{"name": "group", "children": [1]}, {"name": "triangle", "mesh": 0}],
 "scenes": [{"nodes": [0]}]})";
  const GltfMesh mesh = read_gltf_mesh(path("tri.gltf"));
  EXPECT_EQ(mesh.path, path("tri.gltf"));
  EXPECT_EQ(mesh.model.meshes.size(), 1u);
  EXPECT_EQ(mesh.roots, std::vector<int>{0});
  EXPECT_EQ(mesh.resource_files, std::vector<std::string>{path("tri angle.bin")});
}

TEST_F(GltfMeshInput, RefusesWhatItCannotReadOrBuildOnNamingTheFile) {
  EXPECT_EQ(error_reading(path("missing.glb")).find("cannot read '" + path("missing.glb") + "'"),
            0u);
  std::ofstream(path("junk.glb")) << "glTF but not really";
  EXPECT_EQ(error_reading(path("junk.glb"))
                .find("'" + path("junk.glb") + "' is not a valid glTF asset: "),
            0u);
  std::ofstream(path("empty.gltf"))
      << R"({"asset": {"version": "2.0"}, "scenes": [{"nodes": []}]})";
  EXPECT_EQ(error_reading(path("empty.gltf")),
            "'" + path("empty.gltf") + "' has no mesh in its scene");
}

}  // namespace
}  // namespace keyframe
