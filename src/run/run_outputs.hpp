// The writers of one run, over a planned animation: opened before anything is
// written, fed every frame, put in place when every frame is whole.
#pragma once

#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>

#include "keyframe/base/atomic_write.hpp"
#include "keyframe/base/created_paths.hpp"
#include "keyframe/camera/frame_state.hpp"
#include "keyframe/gltf/gltf_animation.hpp"
#include "keyframe/gltf/gltf_writer.hpp"
#include "keyframe/load/animation_options.hpp"
#include "keyframe/load/planned_animation.hpp"
#include "keyframe/motion/sampler.hpp"
#include "keyframe/output/frame_files.hpp"

namespace keyframe {

// What the run makes is noted as it goes, and removed should it fail part-way (a full
// disk, an internal error): a failed run leaves no file of its own behind, and what it
// had replaced holds an earlier run's own, whole.
class RunOutputs {
 public:
  RunOutputs(const AnimationOptions& options, const PlannedAnimation& plan,
             const SceneSettings& scene)
      : options_(options), plan_(plan), scene_(scene) {}

  // Opens every output asked for: the tables and the glTF asset first, so that a path
  // that cannot be written (or an asset over a file of the --gltf-mesh model) stops the
  // run before anything else is; then the frames' folder, the template's copy and the trail. What
  // it made before a failure is removed by remove_created(), as for any later one.
  void open();

  // One frame, to every output: its scene and sub-frame scenes, its table row, its
  // glTF keys. `rates`: each object's speeds at the frame, for the pose table.
  void write_frame(const FrameState& frame, const std::vector<MotionRates>& rates);
  // Sub-frame `sub.subframe` of frame `sub.index`, with the blur.
  void write_subframe(const FrameState& sub);
  bool blurs() const { return frames_ && options_.blur.enabled(); }
  bool wants_rates() const { return poses_.has_value(); }

  // Every frame being whole: the asset first (the likeliest to fail, written whole
  // here), then the tables, then the stale frames removed, and last the frame manifest,
  // so that a failure on the way keeps an earlier run's files. Returns the summary.
  std::string finish();

  // After a failure: removes what the run made, the tables' and the asset's
  // temporaries first; the outputs are closed after it.
  void remove_created() noexcept;

 private:
  void open_tables();
  void open_gltf();
  void open_frames();
  void copy_include(const std::string& path, const std::string& name, const std::string& text);
  std::string put_gltf_in_place();
  void commit_tables();
  std::size_t tidy_frames();  // the stale frame files removed
  void write_manifest();
  std::string frames_summary(std::size_t removed) const;

  const AnimationOptions& options_;
  const PlannedAnimation& plan_;
  const SceneSettings& scene_;
  CreatedPaths created_;
  std::optional<StagedFile> poses_, keys_;
  std::optional<GltfRecorder> gltf_channels_;
  std::optional<GltfFile> gltf_;
  std::optional<FrameWriter> frames_;
  int digits_ = 4;
  std::uint64_t written_ = 0, subframes_written_ = 0;
  std::string buffer_, row_;
};

}  // namespace keyframe
