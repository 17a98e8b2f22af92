// Writing 100,000 frames, beside a baseline that writes the same number of files of
// the same sizes with plain open/write/close; and a rerun over unchanged output,
// which must rewrite nothing.
#include <benchmark/benchmark.h>
#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <filesystem>
#include <sstream>
#include <string>
#include <vector>

#include "keyframe/run/run_animation.hpp"

namespace keyframe {
namespace {

namespace fs = std::filesystem;

constexpr std::uint64_t kFrames = 100'000;

fs::path work_dir() {
  const char* dir = std::getenv("KEYFRAME_BENCH_DIR");
  return fs::absolute(dir ? dir : "bench-work");
}

// fly-by is 4 s long: 99,999 steps of 1/24999.75 s make 100,000 frames.
AnimationOptions hundred_thousand_frames(const fs::path& out) {
  AnimationOptions options;
  options.input_path = KEYFRAME_SOURCE_DIR "/examples/fly-by.key";
  options.template_path = KEYFRAME_SOURCE_DIR "/templates/default.inc";
  options.output_prefix = (out / "f_").string();
  options.fps = 24999.75;
  return options;
}

std::string run(const AnimationOptions& options) {
  std::ostringstream messages;
  if (run_animation(options, messages) != kExitSuccess) return "failed: " + messages.str();
  return messages.str();
}

// A complete run kept on disk: the sizes for the baseline, the output for the rerun.
const std::vector<std::size_t>& reference_sizes() {
  static const std::vector<std::size_t> sizes = [] {
    const fs::path dir = work_dir() / "reference";
    fs::remove_all(dir);
    run(hundred_thousand_frames(dir));
    std::vector<std::size_t> out;
    for (const auto& entry : fs::directory_iterator(dir)) {
      if (entry.path().extension() == ".pov") out.push_back(entry.file_size());
    }
    return out;
  }();
  return sizes;
}

void BM_WriteFrames_100k(benchmark::State& state) {
  const fs::path dir = work_dir() / "fresh";
  for (auto _ : state) {
    state.PauseTiming();
    fs::remove_all(dir);
    state.ResumeTiming();
    const std::string messages = run(hundred_thousand_frames(dir));
    if (messages.find("(100000 written, 0 unchanged)") == std::string::npos) {
      state.SkipWithError(messages.c_str());
    }
  }
  state.SetItemsProcessed(state.iterations() * kFrames);
}

// Baseline: the same number of files of the same sizes, open/write/close, no
// temporary name, no rename, no comparison.
void BM_RawWrite_100kFiles(benchmark::State& state) {
  const std::vector<std::size_t>& sizes = reference_sizes();
  if (sizes.size() != kFrames) state.SkipWithError("the reference run failed");
  const fs::path dir = work_dir() / "raw";
  const std::string bytes(8192, 'x');
  for (auto _ : state) {
    state.PauseTiming();
    fs::remove_all(dir);
    fs::create_directories(dir);
    state.ResumeTiming();
    std::string name;
    for (std::size_t i = 0; i < sizes.size(); ++i) {
      name = (dir / ("f_" + std::to_string(i) + ".pov")).string();
      const int fd = ::open(name.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0666);
      if (fd < 0 || ::write(fd, bytes.data(), sizes[i]) != static_cast<ssize_t>(sizes[i]) ||
          ::close(fd) != 0) {
        state.SkipWithError("write failed");
        break;
      }
    }
  }
  state.SetItemsProcessed(state.iterations() * kFrames);
}

// The same run again over its own unchanged output: every file compared, none written.
void BM_RerunUnchanged_100k(benchmark::State& state) {
  if (reference_sizes().size() != kFrames) state.SkipWithError("the reference run failed");
  const AnimationOptions options = hundred_thousand_frames(work_dir() / "reference");
  for (auto _ : state) {
    const std::string messages = run(options);
    if (messages.find("(0 written, 100000 unchanged)") == std::string::npos) {
      state.SkipWithError(messages.c_str());
    }
  }
  state.SetItemsProcessed(state.iterations() * kFrames);
}

BENCHMARK(BM_RawWrite_100kFiles)
    ->Iterations(1)
    ->Repetitions(3)
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();
BENCHMARK(BM_WriteFrames_100k)
    ->Iterations(1)
    ->Repetitions(3)
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();
BENCHMARK(BM_RerunUnchanged_100k)
    ->Iterations(1)
    ->Repetitions(3)
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();

}  // namespace
}  // namespace keyframe
