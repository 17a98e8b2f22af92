// POV-Ray's frame of the moment shown, rendered in the background.
#include "povray_snapshot.hpp"

#include <fcntl.h>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <sstream>
#include <vector>

#include "keyframe/base/atomic_write.hpp"
#include "keyframe/camera/frame_state.hpp"
#include "keyframe/output/scene_writer.hpp"
#include "keyframe/output/trail_writer.hpp"
#include "povray_quality.hpp"

extern char** environ;

namespace keyframe::view {

PovraySnapshot::~PovraySnapshot() { cancel(); }

void PovraySnapshot::clean_up() {
  if (output_fd_ >= 0) ::close(output_fd_);
  output_fd_ = -1;
  if (!folder_.empty()) {
    std::error_code ignored;
    std::filesystem::remove_all(folder_, ignored);
  }
  folder_.clear();
}

void PovraySnapshot::cancel() {
  if (pid_ > 0) {
    ::kill(pid_, SIGTERM);
    ::waitpid(pid_, nullptr, 0);
    pid_ = -1;
  }
  clean_up();
  state_ = State::idle;
  picture_ = {};
}

bool PovraySnapshot::start(ViewedAnimation& animation, double t, bool trail, int width,
                           int height) {
  cancel();
  error_.clear();
  progress_ = 0;
  time_ = t;
  const PlannedAnimation& plan = animation.plan();
  try {
    // In TMPDIR (or /tmp), removed when the render ends.
    std::string pattern =
        (std::filesystem::temp_directory_path() / "keyframe-view-XXXXXX").string();
    if (!::mkdtemp(pattern.data())) {
      throw std::runtime_error("cannot make a folder like " + pattern + ": " +
                               std::strerror(errno));
    }
    folder_ = pattern;
    SceneSettings scene = plan.scene;
    write_file_if_changed(folder_ + "/" + scene.template_include, plan.template_text);
    // Each `pov` include beside the scene, as the batch run copies it beside its frames.
    for (const PlannedObject& object : plan.objects) {
      if (!object.pov_include.empty()) {
        write_file_if_changed(folder_ + "/" + object.pov_include, object.pov_text);
      }
    }
    if (trail) {
      write_trail(folder_ + "/f_", plan);
      scene.trail_include = "f_trail.inc";
    }
    FrameState frame;
    const double position = (t - plan.timing.start) * plan.timing.fps;
    frame.index = static_cast<std::uint64_t>(std::max(0.0, position + 1e-9));
    frame.time = t;
    frame.poses = animation.poses(t);
    frame.camera = animation.camera(t);
    std::string text;
    write_scene(text, scene, plan.objects, frame);
    write_file_if_changed(folder_ + "/f.pov", text);
  } catch (const std::exception& e) {
    error_ = e.what();
    clean_up();
    state_ = State::failed;
    return false;
  }

  int pipe_fds[2];
  if (::pipe2(pipe_fds, O_CLOEXEC) != 0) {
    error_ = std::string("pipe: ") + std::strerror(errno);
    clean_up();
    state_ = State::failed;
    return false;
  }
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_addopen(&actions, STDIN_FILENO, "/dev/null", O_RDONLY, 0);
  posix_spawn_file_actions_adddup2(&actions, pipe_fds[1], STDOUT_FILENO);
  posix_spawn_file_actions_adddup2(&actions, pipe_fds[1], STDERR_FILENO);
  // make render's quality (generated from tools/keyframe_render/quality.py), the
  // window's size, no display of its own, and a PNG with alpha the viewer reads back.
  std::vector<std::string> words{
      "povray",       "+I" + folder_ + "/f.pov",    "+O" + folder_ + "/f.png",
      "+L" + folder_, "+W" + std::to_string(width), "+H" + std::to_string(height)};
  std::istringstream quality(kRenderQuality);
  for (std::string word; quality >> word;) words.push_back(word);
  words.insert(words.end(), {"-D", "+FN"});
  std::vector<char*> argv;
  for (std::string& word : words) argv.push_back(word.data());
  argv.push_back(nullptr);
  const int spawned = ::posix_spawnp(&pid_, "povray", &actions, nullptr, argv.data(), environ);
  posix_spawn_file_actions_destroy(&actions);
  ::close(pipe_fds[1]);
  if (spawned != 0) {
    ::close(pipe_fds[0]);
    pid_ = -1;
    error_ = std::string("cannot start povray: ") + std::strerror(spawned) +
             " (make render installs it)";
    clean_up();
    state_ = State::failed;
    return false;
  }
  output_fd_ = pipe_fds[0];
  ::fcntl(output_fd_, F_SETFL, ::fcntl(output_fd_, F_GETFL) | O_NONBLOCK);
  log_.clear();
  state_ = State::rendering;
  return true;
}

PovraySnapshot::State PovraySnapshot::poll() {
  if (state_ != State::rendering) return state_;
  char buffer[4096];
  for (;;) {
    const ssize_t n = ::read(output_fd_, buffer, sizeof buffer);
    if (n <= 0) break;
    log_.append(buffer, static_cast<std::size_t>(n));
  }
  // "Rendered 15360 of 76800 pixels (20%)", rewritten in place with carriage returns.
  const std::size_t at = log_.rfind("Rendered ");
  if (at != std::string::npos) {
    unsigned long done = 0, total = 0;
    if (std::sscanf(log_.c_str() + at, "Rendered %lu of %lu", &done, &total) == 2 && total > 0) {
      progress_ = static_cast<double>(done) / static_cast<double>(total);
    }
  }
  if (log_.size() > (1 << 20)) log_.erase(0, log_.size() - (1 << 16));
  int status = 0;
  if (::waitpid(pid_, &status, WNOHANG) != pid_) return state_;
  pid_ = -1;
  const std::string png = folder_ + "/f.png";
  if (WIFEXITED(status) && WEXITSTATUS(status) == 0) {
    try {
      picture_ = read_png(png);
      state_ = State::done;
    } catch (const std::exception& e) {
      error_ = e.what();
      state_ = State::failed;
    }
  } else {
    // POV-Ray's first error line says why.
    std::string why = "povray failed";
    const std::size_t e = log_.find("Error");
    if (e != std::string::npos) why += ": " + log_.substr(e, log_.find('\n', e) - e);
    error_ = why;
    state_ = State::failed;
  }
  clean_up();
  return state_;
}

RgbaImage PovraySnapshot::take_picture() {
  RgbaImage picture = std::move(picture_);
  picture_ = {};
  state_ = State::idle;
  return picture;
}

}  // namespace keyframe::view
