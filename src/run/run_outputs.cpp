// The run's writers: POV-Ray scenes, the trail, CSV tables and the glTF asset.
#include "run_outputs.hpp"

#include <algorithm>
#include <filesystem>
#include <sstream>
#include <utility>
#include <vector>

#include "keyframe/base/file_paths.hpp"
#include "keyframe/base/number_format.hpp"
#include "keyframe/output/frame_manifest.hpp"
#include "keyframe/output/pose_table.hpp"
#include "keyframe/output/scene_writer.hpp"
#include "keyframe/output/trail_writer.hpp"

namespace keyframe {

void RunOutputs::open() {
  open_tables();
  open_gltf();
  open_frames();
}

void RunOutputs::open_tables() {
  const auto staged = [&](std::optional<StagedFile>& table, const std::string& path) {
    if (path != "-") created_.create_directories(prefix_directory(path));
    table.emplace(path);
  };
  if (!options_.poses_path.empty()) {
    staged(poses_, options_.poses_path);
    poses_->append(pose_table_header(plan_.scene.named_objects));
  }
  if (!options_.keys_path.empty()) {
    staged(keys_, options_.keys_path);
    keys_->append(key_table(plan_.objects, plan_.timing, plan_.scene.named_objects));
  }
}

void RunOutputs::open_gltf() {
  if (options_.gltf_path.empty()) return;
  gltf_channels_.emplace(plan_.objects, plan_.timing, options_.camera.aspect(), options_.gltf_bake);
  created_.create_directories(prefix_directory(options_.gltf_path));
  gltf_.emplace(options_.gltf_path, *gltf_format(options_.gltf_path), plan_.objects);
}

void RunOutputs::open_frames() {
  digits_ = frame_number_digits(plan_.timing.count);
  const std::string& prefix = options_.output_prefix;
  if (prefix.empty()) return;
  created_.create_directories(prefix_directory(prefix));
  copy_include(options_.template_path, scene_.template_include, plan_.template_text);
  for (const PlannedObject& object : plan_.objects) {
    if (!object.pov_include.empty())
      copy_include(object.pov_path, object.pov_include, object.pov_text);
  }
  if (options_.trail) {
    created_.note_if_new(trail_path(prefix));
    write_trail(prefix, plan_);
  }
  frames_.emplace(prefix, plan_.timing.count, digits_, options_.blur.subframes);
}

// An include the frames name by its file name (the template, a `pov` include), written
// beside them unless it is that file already.
void RunOutputs::copy_include(const std::string& path, const std::string& name,
                              const std::string& text) {
  const std::string copy =
      (std::filesystem::path(prefix_directory(options_.output_prefix)) / name).string();
  std::error_code same_error;
  if (!std::filesystem::equivalent(path, copy, same_error)) {
    created_.note_if_new(copy);
    write_file_if_changed(copy, text);
  }
}

void RunOutputs::write_frame(const FrameState& frame, const std::vector<MotionRates>& rates) {
  if (frames_) {
    write_scene(buffer_, scene_, plan_.objects, frame);
    if (frames_->write(frame.index, buffer_) == WriteResult::written) ++written_;
  }
  if (poses_) {
    row_.clear();
    append_pose_rows(row_, frame, rates, plan_.scene.named_objects ? &plan_.objects : nullptr);
    poses_->append(row_);
  }
  if (gltf_channels_) gltf_channels_->add_frame(frame);
}

void RunOutputs::write_subframe(const FrameState& sub) {
  write_scene(buffer_, scene_, plan_.objects, sub);
  if (frames_->write_subframe(sub.index, sub.subframe, buffer_) == WriteResult::written) {
    ++subframes_written_;
  }
}

std::string RunOutputs::put_gltf_in_place() {
  if (!gltf_) return {};
  GltfAnimation animation = gltf_channels_->finish();
  gltf_channels_.reset();
  const std::string channels = animation.describe();
  created_.note_if_new(options_.gltf_path);
  if (gltf_format(options_.gltf_path) == GltfFormat::text) {
    created_.note_if_new(gltf_buffer_path(options_.gltf_path));
  }
  const WriteResult result = gltf_->write(std::move(animation));
  return "keyframe: glTF " + options_.gltf_path + ": " + channels + " (" +
         (result == WriteResult::written ? "written" : "unchanged") + ")\n";
}

void RunOutputs::commit_tables() {
  for (const auto& [table, path] :
       {std::pair{&poses_, &options_.poses_path}, std::pair{&keys_, &options_.keys_path}}) {
    if (!*table) continue;
    if (*path != "-") created_.note_if_new(*path);
    (*table)->commit();
  }
}

std::size_t RunOutputs::tidy_frames() {
  const std::string& prefix = options_.output_prefix;
  // Only after every frame is in place: an interrupted run removes nothing.
  const std::size_t removed =
      remove_stale_frames(prefix, plan_.timing.count, digits_, options_.blur.subframes);
  if (!options_.trail) remove_stale_trail(prefix);
  return removed;
}

void RunOutputs::write_manifest() {
  const std::string& prefix = options_.output_prefix;
  std::vector<std::string> includes{scene_.template_include};
  for (const PlannedObject& object : plan_.objects) {
    const auto& listed = includes;
    if (!object.pov_include.empty() &&
        std::find(listed.begin(), listed.end(), object.pov_include) == listed.end()) {
      includes.push_back(object.pov_include);
    }
  }
  if (options_.trail) includes.push_back(scene_.trail_include);
  const std::string manifest = frame_manifest_path(prefix);
  created_.note_if_new(manifest);
  write_file_if_changed(
      manifest, frame_manifest_text({prefix, plan_.timing.count, digits_, options_.blur.subframes,
                                     options_.blur.shutter, options_.fps, plan_.timing.start,
                                     options_.camera.width, options_.camera.height, includes}));
}

std::string RunOutputs::frames_summary(std::size_t removed) const {
  const std::string& prefix = options_.output_prefix;
  const std::uint64_t count = plan_.timing.count;
  std::ostringstream summary;
  summary << "keyframe: " << count << (count == 1 ? " frame, " : " frames, ")
          << format_number(plan_.target->end_time() - plan_.target->start_time()) << " s at "
          << format_number(options_.fps) << " fps: " << frame_path(prefix, 0, digits_);
  if (count > 1) summary << " .. " << frame_path(prefix, count - 1, digits_);
  summary << " (" << written_ << " written, " << count - written_ << " unchanged";
  if (removed > 0) summary << ", " << removed << " stale frame files removed";
  summary << ")\n";
  if (blurs()) {
    const int n = options_.blur.subframes;
    const std::uint64_t subframes = count * static_cast<std::uint64_t>(n);
    summary << "keyframe: motion blur: " << n << " sub-frames a frame, shutter "
            << format_number(options_.blur.shutter) << " ("
            << format_number(options_.blur.shutter * 360)
            << " degrees): " << subframe_path(prefix, 0, digits_, 0) << " .. "
            << subframe_path(prefix, count - 1, digits_, n - 1) << " (" << subframes_written_
            << " written, " << subframes - subframes_written_ << " unchanged)\n";
  }
  return summary.str();
}

std::string RunOutputs::finish() {
  const std::string gltf_line = put_gltf_in_place();
  commit_tables();
  if (!frames_) return gltf_line;
  const std::size_t removed = tidy_frames();
  // Last: the tools trust it to describe frames that are all in place.
  write_manifest();
  return frames_summary(removed) + gltf_line;
}

void RunOutputs::remove_created() noexcept {
  // The staged tables and asset go first: each takes its temporary with it, which
  // leaves their folders empty for created_ to remove.
  poses_.reset();
  keys_.reset();
  gltf_.reset();
  gltf_channels_.reset();
  if (frames_) frames_->remove_created();
  frames_.reset();
  created_.remove();
}

}  // namespace keyframe
