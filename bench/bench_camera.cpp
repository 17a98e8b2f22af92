// The camera stage's cost: planning a clip (once a run) and one view a frame (in
// order, as the tool asks), for each mode, on the pose benchmark's track (100 keys,
// 2971 frames at 30 fps). tools/bench sets them beside one pose a frame.
#include <benchmark/benchmark.h>

#include "bench_support.hpp"
#include "keyframe/camera/camera.hpp"

namespace keyframe {
namespace {

struct Clip {
  Interpolator interpolator{bench::bench_track(), {}};
  FrameTiming timing = *frame_timing(bench::bench_track().start_time(),
                                     bench::bench_track().end_time(), 30, 1'000'000);
  PathBounds bounds = sample_path_bounds(interpolator, timing);
};

const Clip& clip() {
  static const Clip c;
  return c;
}

CameraSettings settings_for(CameraMode mode) {
  CameraSettings settings;
  settings.mode = mode;
  return settings;
}

// Planning the whole clip, as a share of a frame: the time divided by the frames.
void plan_benchmark(benchmark::State& state, CameraMode mode) {
  const Clip& c = clip();
  for (auto _ : state) {
    CameraPlanner planner(c.interpolator, c.timing, settings_for(mode), c.bounds, nullptr);
    benchmark::DoNotOptimize(planner.location_max());
  }
  state.SetItemsProcessed(state.iterations() * static_cast<std::int64_t>(c.timing.count));
}

// One view a frame, frames in order; the object's positions are sampled beforehand.
void view_benchmark(benchmark::State& state, CameraMode mode) {
  const Clip& c = clip();
  std::vector<Vec3> positions;
  Sampler sampler(c.interpolator);
  for (std::uint64_t i = 0; i < c.timing.count; ++i) {
    positions.push_back(sampler.position(c.timing.time(i)));
  }
  auto planner = std::make_unique<CameraPlanner>(c.interpolator, c.timing, settings_for(mode),
                                                 c.bounds, nullptr);
  std::uint64_t frame = 0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(planner->view(c.timing.time(frame), positions[frame]));
    if (++frame == c.timing.count) {
      frame = 0;
      // The sky carries over from frame to frame: a new clip starts a new planner.
      state.PauseTiming();
      planner = std::make_unique<CameraPlanner>(c.interpolator, c.timing, settings_for(mode),
                                                c.bounds, nullptr);
      state.ResumeTiming();
    }
  }
  state.SetItemsProcessed(state.iterations());
}

void BM_CameraPlan_Frame(benchmark::State& state) { plan_benchmark(state, CameraMode::frame); }
void BM_CameraPlan_Chase(benchmark::State& state) { plan_benchmark(state, CameraMode::chase); }
void BM_CameraPlan_Track(benchmark::State& state) { plan_benchmark(state, CameraMode::track); }
void BM_CameraView_Frame(benchmark::State& state) { view_benchmark(state, CameraMode::frame); }
void BM_CameraView_Chase(benchmark::State& state) { view_benchmark(state, CameraMode::chase); }
void BM_CameraView_Track(benchmark::State& state) { view_benchmark(state, CameraMode::track); }
BENCHMARK(BM_CameraPlan_Frame);
BENCHMARK(BM_CameraPlan_Chase);
BENCHMARK(BM_CameraPlan_Track);
BENCHMARK(BM_CameraView_Frame);
BENCHMARK(BM_CameraView_Chase);
BENCHMARK(BM_CameraView_Track);

}  // namespace
}  // namespace keyframe
