// Frame file names and writing files without ever leaving a half-written one.
#pragma once

#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

namespace keyframe {

// Digits in a frame number: 4, or more when the last index needs them
// (10000 frames are 0000..9999; 10001 frames need 5).
int frame_number_digits(std::uint64_t frame_count);

// PREFIX + zero-padded index + ".pov".
std::string frame_path(std::string_view prefix, std::uint64_t index, int digits);

// PREFIX + zero-padded index + "_s" + two-digit `subframe` + ".pov": one of a blurred
// frame's sub-frame scenes (motion_blur.hpp), beside the frame's own scene.
std::string subframe_path(std::string_view prefix, std::uint64_t index, int digits, int subframe);

// Directory part of the prefix ("out/anim_" -> "out", "anim_" -> ".").
std::string prefix_directory(std::string_view prefix);

enum class WriteResult { written, unchanged };

// Writes `content` to `path` unless the file already holds exactly that (then its
// mtime is kept, so make does not redo what depends on it). The content goes to a
// temporary file in the same directory first and is renamed into place, so `path`
// is at every moment either the old file or the whole new one.
// Throws std::runtime_error with a message naming the path on any failure.
WriteResult write_file_if_changed(const std::string& path, std::string_view content);

// A file written in pieces (a table of a million rows), never held whole: the pieces
// go to a temporary file beside `path`, which replaces `path` on commit() unless both
// hold the same bytes (then `path` keeps its time, as write_file_if_changed). A
// StagedFile destroyed before commit() (a run that failed) removes its temporary, so
// `path` is the old file or the whole new one. "-" is standard output, written as the
// pieces come. Every failure throws std::runtime_error naming the path.
class StagedFile {
 public:
  explicit StagedFile(const std::string& path);
  ~StagedFile();
  StagedFile(const StagedFile&) = delete;
  StagedFile& operator=(const StagedFile&) = delete;

  // Buffers `text`; written out a block at a time. A block or more is written as it
  // is, not copied (a glTF asset of a million frames is one 40 MB piece).
  void append(std::string_view text) {
    if (text.size() >= kBlock) {
      flush();
      write_out(text);
      return;
    }
    buffer_ += text;
    if (buffer_.size() >= kBlock) flush();
  }
  WriteResult commit();

 private:
  static constexpr std::size_t kBlock = 1 << 16;
  void flush();
  void write_out(std::string_view text);
  bool to_stdout_;
  std::string shown_, name_, temporary_, buffer_;
  int directory_fd_ = -1, fd_ = -1;
};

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

// True when the two paths name one file: the same path once made absolute and
// resolved (neither need exist), or the same file under two names (a hard link).
bool same_file(const std::string& a, const std::string& b);

// Creates a directory and its parents; throws std::runtime_error on failure.
void create_directories(const std::string& directory);

// The files and directories a run made that were not there before it, to remove should
// it fail part-way, so that a failed run leaves nothing of its own behind. (The frames
// are FrameWriter's to remove: a million names need not be kept.)
class CreatedPaths {
 public:
  // create_directories(), noting each directory it makes.
  void create_directories(const std::string& directory);
  // Notes `path` as made by this run when it does not exist yet: call before making it.
  void note_if_new(const std::string& path);
  // Removes the files noted, then the directories, deepest first, each only while it is
  // empty. Failures are ignored: the run is failing already.
  void remove() noexcept;

 private:
  std::vector<std::string> files_, directories_;
};

// Whole contents of a file, or of standard input for "-"; throws std::runtime_error.
std::string read_input(const std::string& path);

}  // namespace keyframe
