// Output paths: checked before the run writes anything.
#include "keyframe/run/output_paths.hpp"

#include <filesystem>

#include "keyframe/base/file_paths.hpp"
#include "keyframe/gltf/gltf_writer.hpp"
#include "keyframe/output/frame_files.hpp"
#include "keyframe/output/frame_manifest.hpp"
#include "keyframe/output/trail_writer.hpp"

namespace keyframe {

std::string table_path_clash(const std::string& path, const std::string& prefix,
                             const std::vector<RunFile>& others) {
  if (path == "-") return {};
  std::error_code error;
  if (std::filesystem::is_directory(path, error)) return "'" + path + "' is a folder";
  for (const RunFile& other : others) {
    if (!other.path.empty() && other.path != "-" && same_file(path, other.path)) {
      return "'" + path + "' would overwrite " + other.what;
    }
  }
  if (!prefix.empty() && is_frame_file_name(prefix, path)) {
    return "'" + path +
           "' is named as a frame (OUTPREFIX + digits + .pov or .png), which the run writes "
           "or removes";
  }
  return {};
}

// An output written over a file the run reads or writes would destroy it silently.
void check_output_paths(const AnimationOptions& options, const PlannedAnimation& plan,
                        const std::string& template_copy_path) {
  const std::string gltf_buffer =
      gltf_format(options.gltf_path) == GltfFormat::text ? gltf_buffer_path(options.gltf_path) : "";
  const std::vector<RunFile> outputs{{options.poses_path, "the --poses table"},
                                     {options.keys_path, "the --keys table"},
                                     {options.gltf_path, "the --gltf asset"},
                                     {gltf_buffer, "the --gltf asset's buffer"}};
  const char* const names[] = {"--poses", "--keys", "--gltf", "--gltf"};
  const bool frames = !options.output_prefix.empty();
  for (std::size_t i = 0; i < outputs.size(); ++i) {
    if (outputs[i].path.empty()) continue;
    std::vector<RunFile> others = plan.inputs;
    if (frames) {
      others.push_back({template_copy_path, "the template's copy beside the frames"});
      for (const PlannedObject& object : plan.objects) {
        if (object.pov_include.empty()) continue;
        const std::string copy =
            (std::filesystem::path(prefix_directory(options.output_prefix)) / object.pov_include)
                .string();
        others.push_back({copy, "object " + object.name + "'s pov include beside the frames"});
      }
      others.push_back({trail_path(options.output_prefix), "the trail include (--trail)"});
      others.push_back({frame_manifest_path(options.output_prefix), "the frame manifest"});
    }
    for (std::size_t j = 0; j < outputs.size(); ++j) {
      if (j != i) others.push_back(outputs[j]);
    }
    const std::string clash = table_path_clash(outputs[i].path, options.output_prefix, others);
    if (!clash.empty()) throw UsageError(std::string(names[i]) + ": " + clash);
  }
}

}  // namespace keyframe
