// Frame file names, and writing and tidying the frames of a run: the one place that
// says how a frame, a sub-frame scene and their temporaries are named.
#pragma once

#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include "keyframe/base/atomic_write.hpp"

namespace keyframe {

// Digits in a frame number: 4, or more when the last index needs them
// (10000 frames are 0000..9999; 10001 frames need 5).
int frame_number_digits(std::uint64_t frame_count);

// PREFIX + zero-padded index + ".pov".
std::string frame_path(std::string_view prefix, std::uint64_t index, int digits);

// PREFIX + zero-padded index + "_s" + two-digit `subframe` + ".pov": one of a blurred
// frame's sub-frame scenes (motion_blur.hpp), beside the frame's own scene.
std::string subframe_path(std::string_view prefix, std::uint64_t index, int digits, int subframe);

// Writes the frames of one run, each as write_file_if_changed() would, but faster
// for many: the directory is opened once and listed once, so a frame that did not
// exist is written without trying to read it, and names resolve from the directory.
// A new frame is written into an unnamed file (O_TMPFILE) and linked into place when
// whole, which costs one directory entry instead of a temporary name's two and a
// rename; a changed one goes through a temporary name and a rename as before.
// Sub-frame scenes (subframes > 1) are written the same way, under subframe_path().
class FrameWriter {
 public:
  // Throws std::runtime_error when the prefix's directory cannot be opened or listed.
  FrameWriter(const std::string& prefix, std::uint64_t frame_count, int digits, int subframes = 1);
  ~FrameWriter();
  FrameWriter(const FrameWriter&) = delete;
  FrameWriter& operator=(const FrameWriter&) = delete;

  // Frame `index` (below frame_count) with `content`; throws as write_file_if_changed.
  WriteResult write(std::uint64_t index, std::string_view content);
  // Sub-frame `subframe` (below the writer's `subframes`) of frame `index`.
  WriteResult write_subframe(std::uint64_t index, int subframe, std::string_view content);

  // Removes every frame and sub-frame scene written so far that did not exist when the
  // writer was made: a run that fails part-way leaves none of its own (those it
  // replaced stay, whole). Failures to remove are ignored: the run is failing already.
  void remove_created() noexcept;

 private:
  // Writes `content` under name_; `present`: the name existed when the writer was made.
  WriteResult write_named(bool present, std::string_view content);
  // The prefix's directory part as given ("out/" for "out/f_"), for messages.
  std::string_view head() const {
    return std::string_view(prefix_).substr(0, prefix_.size() - stem_.size());
  }
  std::string prefix_, stem_;
  int digits_;
  int subframes_;  // 0 without sub-frames
  int directory_fd_ = -1;
  std::vector<bool> present_;            // frames that existed when the writer was made
  std::vector<bool> present_subframes_;  // and sub-frames, frame * subframes_ + k
  std::uint64_t written_to_ = 0;         // every frame written is below this
  bool link_new_files_ = true;           // O_TMPFILE works here (until shown otherwise)
  std::string name_, scratch_;
};

// Removes what an earlier run with the same prefix left beyond this run's frames:
// files named PREFIX + digits + ".pov" or ".png" that are not one of this run's
// `frame_count` names with `digits` digits (a longer run, or one padded wider); the
// sub-frame scenes PREFIX + digits + "_s" + two digits + ".pov" that are not one of
// this run's (a run with more sub-frames, or blurred when this one is not: `subframes`
// is this run's --motion-blur); and the temporary files of either, ".pov.tmp.XXXXXX",
// of a run that was killed. Nothing else is touched. Returns how many files were
// removed; throws std::runtime_error when one cannot be.
std::size_t remove_stale_frames(const std::string& prefix, std::uint64_t frame_count, int digits,
                                int subframes = 1);

// True when `path` is a name a run with `prefix` owns as a frame: in the prefix's
// directory, PREFIX + digits + ".pov" or ".png", a sub-frame scene, or the temporary
// file of either (a name remove_stale_frames() may remove).
bool is_frame_file_name(const std::string& prefix, const std::string& path);

}  // namespace keyframe
