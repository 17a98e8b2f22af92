// glTF export, second half (b): the asset file, its model (gltf_model.cpp) serialised
// by tinygltf into a staged file.
#include "keyframe/gltf/gltf_writer.hpp"

#include <tiny_gltf.h>

#include <algorithm>
#include <cctype>
#include <cstring>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <regex>
#include <sstream>

#include "gltf_model.hpp"
#include "gltf_model_merge.hpp"
#include "keyframe/base/file_paths.hpp"
#include "keyframe/input/gltf_mesh.hpp"

namespace keyframe {

namespace {

std::string lower(std::string text) {
  for (char& c : text) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return text;
}

// tinygltf 2.7 writes two optional fields even when they are unset: a channel's
// target node as -1 (KHR_animation_pointer requires it absent) and a camera's zfar as
// 0 (absent means an infinite projection; 0 is invalid). Each such field is blanked
// out with spaces of the same length, which leaves valid JSON of the same size (so a
// .glb's chunk lengths still hold). In glTF "node" and "zfar" are only ever those
// fields, and a comma always follows them: "path" comes after "node", "znear" after
// "zfar" (tinygltf writes keys in order).
void blank_unset_fields(std::string& json, std::size_t begin, std::size_t end) {
  static const std::regex unset(R"(("node"\s*:\s*-1|"zfar"\s*:\s*0(\.0)?)\s*,)");
  const std::string part = json.substr(begin, end - begin);
  for (auto it = std::sregex_iterator(part.begin(), part.end(), unset);
       it != std::sregex_iterator(); ++it) {
    json.replace(begin + static_cast<std::size_t>(it->position()),
                 static_cast<std::size_t>(it->length()), static_cast<std::size_t>(it->length()),
                 ' ');
  }
}

// A buffer's file name as a URI reference: RFC 3986's unreserved characters as they
// are, every other byte percent-encoded ("my anim.bin" -> "my%20anim.bin").
std::string uri_of_file_name(const std::string& name) {
  static const char* const hex = "0123456789ABCDEF";
  std::string uri;
  for (unsigned char c : name) {
    if (std::isalnum(c) || c == '-' || c == '.' || c == '_' || c == '~') {
      uri += static_cast<char>(c);
    } else {
      uri += '%';
      uri += hex[c >> 4];
      uri += hex[c & 15];
    }
  }
  return uri;
}

// A .glb as tinygltf streams it, passed on to a staged file as it comes, except for
// the JSON chunk: held until whole, for blank_unset_fields. GLB: a 12-byte
// header, the JSON chunk's length and type (8 bytes), the JSON, then the binary chunk.
class GlbSink : public std::streambuf {
 public:
  explicit GlbSink(StagedFile& file) : file_(file) {}
  // The JSON chunk was seen whole and passed on.
  bool whole() const { return passed_head_; }

 protected:
  std::streamsize xsputn(const char* bytes, std::streamsize count) override {
    std::string_view piece(bytes, static_cast<std::size_t>(count));
    while (!passed_head_ && !piece.empty()) {
      const std::size_t take = std::min(piece.size(), head_size_ - head_.size());
      head_.append(piece.substr(0, take));
      piece.remove_prefix(take);
      if (head_.size() == kHeaderSize && head_size_ == kHeaderSize) {
        std::uint32_t json_length = 0;
        std::memcpy(&json_length, head_.data() + 12, 4);
        head_size_ = kHeaderSize + json_length;
      }
      if (head_.size() == head_size_ && head_size_ > kHeaderSize) {
        blank_unset_fields(head_, kHeaderSize, head_.size());
        file_.append(head_);
        passed_head_ = true;
      }
    }
    if (!piece.empty()) file_.append(piece);
    return count;
  }
  int_type overflow(int_type c) override {
    if (traits_type::eq_int_type(c, traits_type::eof())) return traits_type::not_eof(c);
    const char byte = traits_type::to_char_type(c);
    xsputn(&byte, 1);
    return c;
  }

 private:
  static constexpr std::size_t kHeaderSize = 20;
  StagedFile& file_;
  std::string head_;
  std::size_t head_size_ = kHeaderSize;
  bool passed_head_ = false;
};

}  // namespace

struct GltfFile::Model {
  std::vector<internal::SourceModel> models;  // every object's model, each once
  std::vector<internal::ObjectShape> shapes;  // each object's
  std::optional<StagedFile> file, buffer;
};

namespace {
bool ends_with(const std::string& text, const char* end) {
  const std::size_t n = std::strlen(end);
  return text.size() >= n && lower(text.substr(text.size() - n)) == end;
}
}  // namespace

std::optional<GltfFormat> gltf_format(const std::string& path) {
  if (ends_with(path, ".glb")) return GltfFormat::binary;
  if (ends_with(path, ".gltf")) return GltfFormat::text;
  return std::nullopt;
}

std::string gltf_buffer_path(const std::string& gltf_path) {
  return gltf_path.substr(0, gltf_path.size() - std::strlen(".gltf")) + ".bin";
}

namespace {

// The asset and its .bin may not overwrite a file of a model it is built from.
void check_not_over(const std::string& path, GltfFormat format, const GltfMesh& mesh) {
  for (const std::string& file : mesh.resource_files) {
    for (const std::string& output :
         {path, format == GltfFormat::text ? gltf_buffer_path(path) : std::string()}) {
      if (!output.empty() && same_file(output, file)) {
        throw GltfError("--gltf: '" + output + "' would overwrite '" + file +
                        "', a file of the --gltf-mesh model");
      }
    }
  }
}

// The objects' models, each once (whether the objects share its reading, as for
// --gltf-mesh, or each read the same file, as for `mesh FILE` on several lines), checked
// as the asset will hold them; `shapes` gets what shows each object.
std::vector<const GltfMesh*> checked_models(const std::string& path, GltfFormat format,
                                            const std::deque<PlannedObject>& objects,
                                            std::vector<internal::ObjectShape>& shapes) {
  std::vector<const GltfMesh*> meshes;
  for (const PlannedObject& object : objects) {
    internal::ObjectShape& shape = shapes.emplace_back();
    shape.radius = object.radius;
    const GltfMesh* mesh = object.mesh.get();
    if (!mesh) continue;
    const auto seen = std::find_if(meshes.begin(), meshes.end(), [&](const GltfMesh* other) {
      return other == mesh || same_file(other->path, mesh->path);
    });
    shape.model = static_cast<int>(seen - meshes.begin());
    if (seen != meshes.end()) continue;
    check_not_over(path, format, *mesh);
    // Appended after the first, its indices move; in an extension keyframe does not
    // know they would not.
    const std::optional<std::string> extension =
        meshes.empty() ? std::nullopt : internal::unmovable_extension(mesh->model);
    if (extension) {
      throw GltfError("--gltf: '" + mesh->path + "' (the mesh of object " + object.name +
                      ") uses " + *extension +
                      ", which the asset cannot keep in a second model; only the scene's first "
                      "model may use it");
    }
    meshes.push_back(mesh);
  }
  return meshes;
}

}  // namespace

void check_gltf_models(const std::string& path, GltfFormat format,
                       const std::deque<PlannedObject>& objects) {
  std::vector<internal::ObjectShape> shapes;
  checked_models(path, format, objects, shapes);
}

GltfFile::GltfFile(const std::string& path, GltfFormat format,
                   const std::deque<PlannedObject>& objects)
    : path_(path), format_(format), model_(std::make_unique<Model>()) {
  for (const GltfMesh* mesh : checked_models(path, format, objects, model_->shapes)) {
    // A copy: the asset is built by taking it apart.
    model_->models.push_back({mesh->model, mesh->roots});
  }
  try {
    model_->file.emplace(path);
    if (format == GltfFormat::text) model_->buffer.emplace(gltf_buffer_path(path));
  } catch (const std::runtime_error& e) {
    throw GltfError(std::string("--gltf: ") + e.what());
  }
}

GltfFile::~GltfFile() = default;

WriteResult GltfFile::write(GltfAnimation animation) {
  tinygltf::Model model =
      internal::build_gltf_model(std::move(model_->models), model_->shapes, animation);

  tinygltf::TinyGLTF writer;
  try {
    if (format_ == GltfFormat::binary) {
      // Straight into the staged file, the JSON chunk blanked on its way: the asset is
      // never held whole a second time (a million frames are 40 MB).
      GlbSink sink(*model_->file);
      std::ostream out(&sink);
      out.exceptions(std::ios::badbit);  // a failed write rethrows the file's error
      if (!writer.WriteGltfSceneToStream(&model, out, false, true) || !sink.whole()) {
        throw GltfError("--gltf: tinygltf could not write '" + path_ + "'");
      }
      return model_->file->commit();
    }
    // The buffer goes to NAME.bin, written here; tinygltf writes the JSON without it
    // (its stream form would embed the buffer as base64), and the buffer's entry is set
    // afterwards through nlohmann::json, tinygltf's own JSON library.
    std::vector<unsigned char> bin = std::move(model.buffers[0].data);
    model.buffers[0].data.clear();
    std::ostringstream out;
    if (!writer.WriteGltfSceneToStream(&model, out, true, false)) {
      throw GltfError("--gltf: tinygltf could not write '" + path_ + "'");
    }
    model = tinygltf::Model();
    std::string text = out.str();
    blank_unset_fields(text, 0, text.size());
    nlohmann::json json = nlohmann::json::parse(text);
    json["buffers"][0] = {
        {"byteLength", bin.size()},
        {"uri",
         uri_of_file_name(std::filesystem::path(gltf_buffer_path(path_)).filename().string())}};
    model_->buffer->append(std::string_view(reinterpret_cast<const char*>(bin.data()), bin.size()));
    std::vector<unsigned char>().swap(bin);
    model_->file->append(json.dump(2) + "\n");
    const bool buffer_written = model_->buffer->commit() == WriteResult::written;
    const bool file_written = model_->file->commit() == WriteResult::written;
    return buffer_written || file_written ? WriteResult::written : WriteResult::unchanged;
  } catch (const GltfError&) {
    throw;
  } catch (const std::runtime_error& e) {
    throw GltfError(std::string("--gltf: ") + e.what());
  }
}

}  // namespace keyframe
