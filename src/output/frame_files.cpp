// Frame file names, and writing and tidying the frames of a run.
#include "keyframe/output/frame_files.hpp"

#include <dirent.h>
#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <filesystem>
#include <stdexcept>
#include <vector>

#include "keyframe/base/atomic_write.hpp"
#include "keyframe/base/file_paths.hpp"

namespace keyframe {

namespace {

constexpr std::string_view kSubframeMark = "_s";  // PREFIX0042_s03.pov

}  // namespace

int frame_number_digits(std::uint64_t frame_count) {
  int digits = 1;
  for (std::uint64_t last = frame_count > 0 ? frame_count - 1 : 0; last >= 10; last /= 10) {
    ++digits;
  }
  return digits < 4 ? 4 : digits;
}

namespace {

// PREFIX + zero-padded index, no extension.
std::string frame_stem(std::string_view prefix, std::uint64_t index, int digits) {
  std::string number = std::to_string(index);
  std::string path(prefix);
  if (static_cast<int>(number.size()) < digits) path.append(digits - number.size(), '0');
  path += number;
  return path;
}

}  // namespace

std::string frame_path(std::string_view prefix, std::uint64_t index, int digits) {
  return frame_stem(prefix, index, digits) + ".pov";
}

std::string subframe_path(std::string_view prefix, std::uint64_t index, int digits, int subframe) {
  std::string path = frame_stem(prefix, index, digits);
  path += kSubframeMark;
  path += static_cast<char>('0' + subframe / 10);
  path += static_cast<char>('0' + subframe % 10);
  path += ".pov";
  return path;
}
namespace {

bool all_digits(std::string_view s) {
  return !s.empty() && s.find_first_not_of("0123456789") == std::string_view::npos;
}

// What a directory entry named `name` is to a run with prefix stem `stem`.
enum class EntryKind { other, frame, subframe, temporary };

// `number`: the frame's digits; `subframe`: for a sub-frame scene (and its temporary),
// its two-digit number, else -1.
EntryKind classify(std::string_view name, std::string_view stem, std::string_view& number,
                   int& subframe) {
  subframe = -1;
  if (name.substr(0, stem.size()) != stem) return EntryKind::other;
  std::string_view rest = name.substr(stem.size());
  const std::size_t digits_end = rest.find_first_not_of("0123456789");
  number = rest.substr(0, digits_end);
  if (!all_digits(number)) return EntryKind::other;
  std::string_view extension = rest.substr(number.size());
  if (extension == ".pov" || extension == ".png") return EntryKind::frame;
  // A sub-frame scene: PREFIX + digits + "_s" + two digits + ".pov" (never a PNG: the
  // renderer keeps its sub-frame images to itself).
  const std::string_view sub = extension.substr(0, kSubframeMark.size() + 2);
  if (sub.size() == kSubframeMark.size() + 2 &&
      sub.substr(0, kSubframeMark.size()) == kSubframeMark &&
      all_digits(sub.substr(kSubframeMark.size()))) {
    subframe = (sub[kSubframeMark.size()] - '0') * 10 + (sub[kSubframeMark.size() + 1] - '0');
    extension.remove_prefix(sub.size());
    if (extension == ".pov") return EntryKind::subframe;
  }
  // A temporary frame that a killed run left: PREFIX + digits (+ "_s" + two digits) +
  // ".pov.tmp." + 6 characters.
  const std::string_view mark = extension.substr(0, 4 + kTemporaryMark.size());
  const std::string_view suffix = extension.substr(mark.size());
  if (mark.substr(0, 4) == ".pov" && mark.substr(4) == kTemporaryMark &&
      is_temporary_suffix(suffix)) {
    return EntryKind::temporary;
  }
  return EntryKind::other;
}

}  // namespace

bool is_frame_file_name(const std::string& prefix, const std::string& path) {
  const std::string stem = name_part(prefix), name = name_part(path);
  std::string_view number;
  int subframe;
  if (classify(name, stem, number, subframe) == EntryKind::other) return false;
  return same_file(prefix_directory(prefix), prefix_directory(path));
}

std::size_t remove_stale_frames(const std::string& prefix, std::uint64_t frame_count, int digits,
                                int subframes) {
  namespace fs = std::filesystem;
  const std::string directory = prefix_directory(prefix);
  const std::string stem = name_part(prefix);
  std::vector<fs::path> stale;
  std::error_code error;
  for (const auto& entry : fs::directory_iterator(directory, error)) {
    const std::string name = entry.path().filename().string();
    std::string_view number;
    int subframe;
    const EntryKind kind = classify(name, stem, number, subframe);
    if (kind == EntryKind::other) continue;
    // One of this run's frames: exactly `digits` digits and an index below the count;
    // or one of their sub-frame scenes, when this run blurs and has that many.
    const bool ours = (kind == EntryKind::frame ||
                       (kind == EntryKind::subframe && subframes > 1 && subframe < subframes));
    const bool current = ours && static_cast<int>(number.size()) == digits && number.size() <= 19 &&
                         std::stoull(std::string(number)) < frame_count;
    if (!current && entry.is_regular_file()) stale.push_back(entry.path());
  }
  if (error) throw std::runtime_error("cannot list '" + directory + "': " + error.message());
  for (const fs::path& path : stale) {
    if (!fs::remove(path, error) && error) {
      throw std::runtime_error("cannot remove the stale frame '" + path.string() +
                               "': " + error.message());
    }
  }
  return stale.size();
}

FrameWriter::FrameWriter(const std::string& prefix, std::uint64_t frame_count, int digits,
                         int subframes)
    : prefix_(prefix),
      digits_(digits),
      subframes_(subframes > 1 ? subframes : 0),
      present_(frame_count, false),
      present_subframes_(frame_count * static_cast<std::uint64_t>(subframes_), false) {
  stem_ = name_part(prefix);
  directory_fd_ = open_directory(prefix_directory(prefix));
  // Which frames exist already, from one listing: a frame that does not cannot be
  // unchanged, so writing it needs no attempt to read it first.
  const int listing_fd = ::dup(directory_fd_);
  DIR* listing = listing_fd < 0 ? nullptr : ::fdopendir(listing_fd);
  if (listing == nullptr) {
    if (listing_fd >= 0) ::close(listing_fd);
    ::close(directory_fd_);
    throw system_error("cannot list", prefix_directory(prefix));
  }
  while (const dirent* entry = ::readdir(listing)) {
    const std::string_view name = entry->d_name;
    std::string_view number;
    int subframe;
    const EntryKind kind = classify(name, stem_, number, subframe);
    if ((kind != EntryKind::frame && kind != EntryKind::subframe) ||
        number.size() != static_cast<std::size_t>(digits) ||
        name.substr(name.size() - 4) != ".pov") {
      continue;
    }
    std::uint64_t index = 0;
    for (const char c : number) index = index * 10 + static_cast<std::uint64_t>(c - '0');
    if (index >= frame_count) continue;
    if (kind == EntryKind::frame) {
      present_[index] = true;
    } else if (subframe < subframes_) {
      present_subframes_[index * static_cast<std::uint64_t>(subframes_) +
                         static_cast<std::uint64_t>(subframe)] = true;
    }
  }
  ::closedir(listing);
}

FrameWriter::~FrameWriter() { ::close(directory_fd_); }

WriteResult FrameWriter::write(std::uint64_t index, std::string_view content) {
  written_to_ = std::max(written_to_, index + 1);
  name_ = frame_path(stem_, index, digits_);
  return write_named(present_[index], content);
}

WriteResult FrameWriter::write_subframe(std::uint64_t index, int subframe,
                                        std::string_view content) {
  written_to_ = std::max(written_to_, index + 1);
  name_ = subframe_path(stem_, index, digits_, subframe);
  return write_named(present_subframes_[index * static_cast<std::uint64_t>(subframes_) +
                                        static_cast<std::uint64_t>(subframe)],
                     content);
}

void FrameWriter::remove_created() noexcept {
  for (std::uint64_t i = 0; i < written_to_; ++i) {
    try {
      if (!present_[i]) ::unlinkat(directory_fd_, frame_path(stem_, i, digits_).c_str(), 0);
      for (int k = 0; k < subframes_; ++k) {
        if (present_subframes_[i * static_cast<std::uint64_t>(subframes_) +
                               static_cast<std::uint64_t>(k)]) {
          continue;
        }
        ::unlinkat(directory_fd_, subframe_path(stem_, i, digits_, k).c_str(), 0);
      }
    } catch (...) {
      return;  // no memory left for a name: what could not be removed stays
    }
  }
  written_to_ = 0;
}

WriteResult FrameWriter::write_named(bool present, std::string_view content) {
  if (present) {
    if (holds_exactly(directory_fd_, name_.c_str(), content, scratch_)) {
      return WriteResult::unchanged;
    }
  } else if (link_new_files_) {
    if (write_new_file(directory_fd_, name_, content, head())) return WriteResult::written;
    // No O_TMPFILE here (or the frame appeared meanwhile): rename for the rest.
    link_new_files_ = false;
  }
  write_atomically(directory_fd_, name_, content, head());
  return WriteResult::written;
}

}  // namespace keyframe
