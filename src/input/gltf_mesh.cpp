// --gltf-mesh: reading the user's model, and checking it.
#include "keyframe/input/gltf_mesh.hpp"

#include <cctype>
#include <cerrno>
#include <cstring>
#include <filesystem>
#include <fstream>

namespace keyframe {

namespace {

// A .glb or a .gltf (by its first bytes, not its name), with every buffer and image it
// refers to.
tinygltf::Model load_mesh(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw GltfMeshError("cannot read '" + path + "': " + std::strerror(errno));
  char magic[4] = {};
  in.read(magic, 4);
  const bool binary = in.gcount() == 4 && std::memcmp(magic, "glTF", 4) == 0;
  in.close();
  tinygltf::TinyGLTF loader;
  tinygltf::Model model;
  std::string error, warning;
  const bool ok = binary ? loader.LoadBinaryFromFile(&model, &error, &warning, path)
                         : loader.LoadASCIIFromFile(&model, &error, &warning, path);
  if (!ok) {
    while (!error.empty() && error.back() == '\n') error.pop_back();
    throw GltfMeshError("'" + path + "' is not a valid glTF asset: " +
                        (error.empty() ? "tinygltf could not read it" : error));
  }
  return model;
}

// The root nodes of the model's default scene (of its first, when it names none; its
// nodes without a parent, when it has no scene).
std::vector<int> root_nodes(const tinygltf::Model& model) {
  if (!model.scenes.empty()) {
    const int scene = model.defaultScene >= 0 ? model.defaultScene : 0;
    return model.scenes[static_cast<std::size_t>(scene)].nodes;
  }
  std::vector<bool> child(model.nodes.size(), false);
  for (const tinygltf::Node& node : model.nodes) {
    for (int c : node.children) child[static_cast<std::size_t>(c)] = true;
  }
  std::vector<int> roots;
  for (std::size_t i = 0; i < model.nodes.size(); ++i) {
    if (!child[i]) roots.push_back(static_cast<int>(i));
  }
  return roots;
}

bool shows_a_mesh(const tinygltf::Model& model, const std::vector<int>& nodes) {
  for (int n : nodes) {
    const tinygltf::Node& node = model.nodes[static_cast<std::size_t>(n)];
    if (node.mesh >= 0 || shows_a_mesh(model, node.children)) return true;
  }
  return false;
}

// A --gltf-mesh's buffer or image URI as the path of the file it names (nothing for
// data: URIs), for the check that the asset does not overwrite it.
std::string resource_path(const std::string& model_path, const std::string& uri) {
  if (uri.empty() || uri.compare(0, 5, "data:") == 0) return {};
  std::string decoded;
  for (std::size_t i = 0; i < uri.size(); ++i) {
    if (uri[i] == '%' && i + 2 < uri.size() &&
        std::isxdigit(static_cast<unsigned char>(uri[i + 1])) &&
        std::isxdigit(static_cast<unsigned char>(uri[i + 2]))) {
      decoded += static_cast<char>(std::stoi(uri.substr(i + 1, 2), nullptr, 16));
      i += 2;
    } else {
      decoded += uri[i];
    }
  }
  return (std::filesystem::path(model_path).parent_path() / decoded).string();
}

// What tinygltf leaves unchecked and the asset builds on: glTF 2.x, every index in
// range, and the nodes a forest (no node the child of two, or of itself, no cycle).
void check_structure(const tinygltf::Model& model, const std::string& path) {
  const auto invalid = [&](const std::string& why) {
    return GltfMeshError("'" + path + "' is not a valid glTF asset: " + why);
  };
  if (model.asset.version.compare(0, 2, "2.") != 0) {
    throw invalid("it is glTF " + model.asset.version + ", not 2.0");
  }
  const std::size_t nodes = model.nodes.size();
  const auto check_node = [&](int n, const std::string& where) {
    if (n < 0 || static_cast<std::size_t>(n) >= nodes) {
      throw invalid(where + " names node " + std::to_string(n) + ", which does not exist");
    }
  };
  std::vector<int> parent(nodes, -1);
  for (std::size_t i = 0; i < nodes; ++i) {
    const tinygltf::Node& node = model.nodes[i];
    if (node.mesh >= static_cast<int>(model.meshes.size())) {
      throw invalid("node " + std::to_string(i) + " names mesh " + std::to_string(node.mesh) +
                    ", which does not exist");
    }
    for (int c : node.children) {
      check_node(c, "node " + std::to_string(i));
      if (parent[static_cast<std::size_t>(c)] >= 0 || c == static_cast<int>(i)) {
        throw invalid("node " + std::to_string(c) + " has two parents, or is its own child");
      }
      parent[static_cast<std::size_t>(c)] = static_cast<int>(i);
    }
  }
  // One parent each: a cycle is a walk up that never reaches a root.
  for (std::size_t i = 0; i < nodes; ++i) {
    std::size_t steps = 0;
    for (int n = static_cast<int>(i); n >= 0; n = parent[static_cast<std::size_t>(n)]) {
      if (++steps > nodes) throw invalid("node " + std::to_string(i) + " is in a cycle");
    }
  }
  if (model.defaultScene >= static_cast<int>(model.scenes.size())) {
    throw invalid("the default scene " + std::to_string(model.defaultScene) + " does not exist");
  }
  for (std::size_t s = 0; s < model.scenes.size(); ++s) {
    for (int n : model.scenes[s].nodes) {
      check_node(n, "scene " + std::to_string(s));
      if (parent[static_cast<std::size_t>(n)] >= 0) {
        throw invalid("scene " + std::to_string(s) + " names node " + std::to_string(n) +
                      ", which is not a root");
      }
    }
  }
}

// The files the model's buffers and images name (not data: URIs), as paths.
std::vector<std::string> resource_files(const tinygltf::Model& model,
                                        const std::string& model_path) {
  std::vector<std::string> uris;
  for (const tinygltf::Buffer& buffer : model.buffers) uris.push_back(buffer.uri);
  for (const tinygltf::Image& image : model.images) uris.push_back(image.uri);
  std::vector<std::string> files;
  for (const std::string& uri : uris) {
    const std::string file = resource_path(model_path, uri);
    if (!file.empty()) files.push_back(file);
  }
  return files;
}

}  // namespace

GltfMesh read_gltf_mesh(const std::string& path) {
  GltfMesh mesh;
  mesh.path = path;
  mesh.model = load_mesh(path);
  check_structure(mesh.model, path);
  mesh.roots = root_nodes(mesh.model);
  if (!shows_a_mesh(mesh.model, mesh.roots)) {
    throw GltfMeshError("'" + path + "' has no mesh in its scene");
  }
  mesh.resource_files = resource_files(mesh.model, path);
  return mesh;
}

}  // namespace keyframe
