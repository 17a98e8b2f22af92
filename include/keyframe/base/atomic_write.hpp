// Writing files without ever leaving a half-written one.
//
// Three ways, one for each kind of writer, all staging under the same temporary name
// (kTemporaryMark) and renaming it into place: write_file_if_changed holds the content
// whole, so one read tells whether the file already holds it (a scene, the manifest);
// StagedFile never holds it whole (a table of a million rows, the glTF asset), so it
// compares after writing, reading both files back; write_new_file, for a frame that
// is not there yet (every frame of a first run), links an unnamed file in once whole:
// one directory entry, no temporary name and no rename. One of them alone would
// either hold a table whole, read every frame back, or cost each new frame a rename.
#pragma once

#include <cstdint>
#include <string>
#include <string_view>

namespace keyframe {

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

// The pieces the writers of many files build on (output/frame_files.hpp), at a
// directory opened once rather than by path.

// A temporary beside NAME is NAME + kTemporaryMark + kTemporarySuffix characters
// (letters and digits): a run killed while writing leaves one, for the next run to
// recognise and remove.
constexpr std::string_view kTemporaryMark = ".tmp.";
constexpr std::size_t kTemporarySuffix = 6;
// True when `s` is such a suffix.
bool is_temporary_suffix(std::string_view s);

// Opens a directory to write in; throws system_error (base/file_paths.hpp) on failure.
int open_directory(const std::string& directory);

// True when `name` in `directory_fd` holds exactly `content` (`scratch`: a buffer to
// reuse). A FIFO of that name reads as different rather than hanging the run.
bool holds_exactly(int directory_fd, const char* name, std::string_view content,
                   std::string& scratch);

// Writes `content` to `name` in `directory_fd` through a temporary file in the same
// directory, renamed into place: `name` is at every moment the old file or the whole
// new one. Messages name the path `head` + `name` (head: the directory as the user
// gave it). Throws on failure.
void write_atomically(int directory_fd, const std::string& name, std::string_view content,
                      std::string_view head);

// Writes a file that does not exist yet through an unnamed file (O_TMPFILE) linked
// under `name` once whole. False, having written nothing visible, where that cannot be
// done (no O_TMPFILE, no /proc, `name` appeared): then write_atomically() is the way.
bool write_new_file(int directory_fd, const std::string& name, std::string_view content,
                    std::string_view head);

}  // namespace keyframe
