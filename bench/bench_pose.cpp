// The cost of one pose, for sequential frames, in each mode; and slerp beside Eigen's
// Quaternion::slerp and GLM's slerp on the same inputs.
#include <benchmark/benchmark.h>

#include <Eigen/Geometry>
#include <glm/gtc/quaternion.hpp>
#include <random>
#include <string>
#include <vector>

#include "bench_support.hpp"
#include "keyframe/motion/sampler.hpp"

namespace keyframe {
namespace {

// One pose a frame at 30 fps, frames in order, as the tool samples them.
void pose_benchmark(benchmark::State& state, TranslationMode translation, RotationMode rotation,
                    TangentMode tangents = TangentMode::keys) {
  const Track& track = bench::bench_track();
  InterpolationOptions options;
  options.translation = translation;
  options.rotation = rotation;
  options.tangents = tangents;
  const Interpolator interpolator(track, options);
  Sampler sampler(interpolator);
  const auto timing = frame_timing(track.start_time(), track.end_time(), 30, 1'000'000);
  std::uint64_t frame = 0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(sampler.pose(timing->time(frame)));
    if (++frame == timing->count) frame = 0;
  }
  state.SetItemsProcessed(state.iterations());
}

void BM_Pose_LinearSlerp(benchmark::State& state) {
  pose_benchmark(state, TranslationMode::linear, RotationMode::slerp);
}
void BM_Pose_CatmullRomBezier(benchmark::State& state) {
  pose_benchmark(state, TranslationMode::catmull_rom, RotationMode::bezier);
}
void BM_Pose_CatmullRomSquad(benchmark::State& state) {
  pose_benchmark(state, TranslationMode::catmull_rom, RotationMode::squad);
}
// --tangents time: the same curves with other control points, so the same cost a pose
// is expected; the difference is in building them, once.
void BM_Pose_CatmullRomBezierTime(benchmark::State& state) {
  pose_benchmark(state, TranslationMode::catmull_rom, RotationMode::bezier, TangentMode::time);
}
void BM_Pose_CatmullRomSquadTime(benchmark::State& state) {
  pose_benchmark(state, TranslationMode::catmull_rom, RotationMode::squad, TangentMode::time);
}
BENCHMARK(BM_Pose_LinearSlerp);
BENCHMARK(BM_Pose_CatmullRomBezier);
BENCHMARK(BM_Pose_CatmullRomSquad);
BENCHMARK(BM_Pose_CatmullRomBezierTime);
BENCHMARK(BM_Pose_CatmullRomSquadTime);

// The same 1024 random pairs of unit quaternions and parameters for every slerp.
struct SlerpInputs {
  std::vector<Quat> a, b;
  std::vector<double> u;
};
const SlerpInputs& slerp_inputs() {
  static const SlerpInputs inputs = [] {
    SlerpInputs in;
    std::mt19937_64 random(11);
    std::normal_distribution<double> normal;
    std::uniform_real_distribution<double> unit(0, 1);
    for (int i = 0; i < 1024; ++i) {
      for (std::vector<Quat>* v : {&in.a, &in.b}) {
        const Quat q{normal(random), normal(random), normal(random), normal(random)};
        v->push_back(q * (1 / length(q)));
      }
      in.u.push_back(unit(random));
    }
    return in;
  }();
  return inputs;
}

void BM_Slerp_Keyframe(benchmark::State& state) {
  const SlerpInputs& in = slerp_inputs();
  std::size_t i = 0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(slerp_shortest(in.a[i], in.b[i], in.u[i]));
    i = (i + 1) & 1023;
  }
}

void BM_Slerp_Eigen(benchmark::State& state) {
  const SlerpInputs& in = slerp_inputs();
  std::vector<Eigen::Quaterniond> a, b;
  for (std::size_t k = 0; k < 1024; ++k) {
    a.emplace_back(in.a[k].w, in.a[k].x, in.a[k].y, in.a[k].z);
    b.emplace_back(in.b[k].w, in.b[k].x, in.b[k].y, in.b[k].z);
  }
  std::size_t i = 0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(a[i].slerp(in.u[i], b[i]));
    i = (i + 1) & 1023;
  }
}

void BM_Slerp_Glm(benchmark::State& state) {
  const SlerpInputs& in = slerp_inputs();
  std::vector<glm::dquat> a, b;
  for (std::size_t k = 0; k < 1024; ++k) {
    a.emplace_back(in.a[k].w, in.a[k].x, in.a[k].y, in.a[k].z);
    b.emplace_back(in.b[k].w, in.b[k].x, in.b[k].y, in.b[k].z);
  }
  std::size_t i = 0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(glm::slerp(a[i], b[i], in.u[i]));
    i = (i + 1) & 1023;
  }
}
BENCHMARK(BM_Slerp_Keyframe);
BENCHMARK(BM_Slerp_Eigen);
BENCHMARK(BM_Slerp_Glm);

}  // namespace
}  // namespace keyframe
