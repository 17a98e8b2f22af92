// Parsing and validating a 1,000,000-key file beside a plain strtod loop over the
// same bytes (the least a reader of numbers must do).
#include <benchmark/benchmark.h>

#include <cstdio>
#include <cstdlib>
#include <random>
#include <string>

#include "keyframe/input/track.hpp"

namespace keyframe {
namespace {

constexpr int kKeys = 1'000'000;

// Numbers as an exporter writes them: a few digits after the point, signs, axes.
const std::string& million_keys() {
  static const std::string text = [] {
    std::mt19937_64 random(3);
    std::uniform_real_distribution<double> coordinate(-100, 100), axis(-1, 1), angle(-360, 360);
    std::string out;
    out.reserve(static_cast<std::size_t>(kKeys) * 64);
    char line[160];
    for (int i = 0; i < kKeys; ++i) {
      std::snprintf(line, sizeof line, "%.3f, %.4f, %.4f, %.4f, %.5f, %.5f, %.5f, %.3f\n", i * 0.04,
                    coordinate(random), coordinate(random), coordinate(random), axis(random),
                    axis(random), axis(random), angle(random));
      out += line;
    }
    return out;
  }();
  return text;
}

void BM_ParseAndValidate_MillionKeys(benchmark::State& state) {
  const std::string& text = million_keys();
  for (auto _ : state) {
    Diagnostics diagnostics("million.key");
    const RawKeyframes raw = parse_keyframes(text, diagnostics);
    const std::optional<Track> track = build_track(raw, {}, diagnostics);
    if (!track || track->size() != kKeys) state.SkipWithError("the text did not validate");
    benchmark::DoNotOptimize(track->end_time());
  }
  state.SetBytesProcessed(state.iterations() * static_cast<std::int64_t>(text.size()));
  state.SetItemsProcessed(state.iterations() * kKeys);
}

// Baseline: strtod over the same bytes, skipping the separators, summing the values.
// No line structure, no checks, no storage.
void BM_StrtodLoop_MillionKeys(benchmark::State& state) {
  const std::string& text = million_keys();
  for (auto _ : state) {
    const char* p = text.c_str();
    const char* const end = p + text.size();
    double sum = 0;
    std::size_t count = 0;
    while (p < end) {
      if (*p == ',' || *p == ' ' || *p == '\n') {
        ++p;
        continue;
      }
      char* next = nullptr;
      sum += std::strtod(p, &next);
      p = next;
      ++count;
    }
    if (count != static_cast<std::size_t>(kKeys) * 8) state.SkipWithError("miscounted");
    benchmark::DoNotOptimize(sum);
  }
  state.SetBytesProcessed(state.iterations() * static_cast<std::int64_t>(text.size()));
  state.SetItemsProcessed(state.iterations() * kKeys);
}

BENCHMARK(BM_ParseAndValidate_MillionKeys)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_StrtodLoop_MillionKeys)->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace keyframe
