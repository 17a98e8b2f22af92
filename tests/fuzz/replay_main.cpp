// Runs the fuzz entry point over saved inputs, for ctest: every file named, and every
// file in every directory named. Without libFuzzer, so it builds with any compiler.
// It names the slowest input and its time (make fuzz's corpus replayed under
// make sanitize's build: no input may take more than 0.1 s, docs/testing.md); the time
// is reported, never tested.
#include <chrono>
#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size);

int main(int argc, char** argv) {
  namespace fs = std::filesystem;
  std::vector<fs::path> inputs;
  for (int i = 1; i < argc; ++i) {
    if (fs::is_directory(argv[i])) {
      for (const auto& entry : fs::directory_iterator(argv[i])) {
        if (entry.is_regular_file()) inputs.push_back(entry.path());
      }
    } else {
      inputs.emplace_back(argv[i]);
    }
  }
  double slowest_ms = 0;
  fs::path slowest;
  for (const fs::path& path : inputs) {
    std::ifstream in(path, std::ios::binary);
    if (!in) {
      std::fprintf(stderr, "cannot read %s\n", path.c_str());
      return 1;
    }
    std::stringstream buffer;
    buffer << in.rdbuf();
    const std::string bytes = buffer.str();
    const auto start = std::chrono::steady_clock::now();
    LLVMFuzzerTestOneInput(reinterpret_cast<const std::uint8_t*>(bytes.data()), bytes.size());
    const double ms =
        std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
    if (ms >= slowest_ms) {
      slowest_ms = ms;
      slowest = path;
    }
  }
  std::printf("%zu inputs replayed; the slowest, %s, in %.1f ms\n", inputs.size(),
              slowest.filename().c_str(), slowest_ms);
  return 0;
}
