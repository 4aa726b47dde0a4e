// The four affinity matrices of a 2,000-frame clip, alone and together with computing the
// aspects. Arg = thread count.
//   synthetic: aspects shaped like a 31-joint CMU skeleton — positions and velocities 31 x 3
//              columns, angles 17 quaternion blocks, angular speeds 18 single columns
//   real:      cmu_01_01 (2,752 frames at 120 fps) analysed at 87.2 fps = 2,000 frames
#include <benchmark/benchmark.h>
#include <random>

#include "affinity/affinity.h"
#include "motion/clip.h"
#include "util/parallel.h"

namespace synopsis {
namespace {

constexpr int kFrames = 2000;

// A random walk per column (nearby frames similar, as in motion); quaternion blocks normalized.
Aspect random_aspect(AspectKind kind, int blocks, int width, bool quaternion, unsigned seed) {
  std::mt19937 rng(seed);
  std::normal_distribution<double> step(0.0, 0.05);
  Aspect a;
  a.kind = kind;
  a.features.resize(kFrames, blocks * width);
  for (int b = 0; b < blocks; ++b) a.blocks.push_back({b, b * width, width, quaternion, 0.5 + 0.05 * b});
  Eigen::RowVectorXd state = Eigen::RowVectorXd::Zero(blocks * width);
  if (quaternion)
    for (int b = 0; b < blocks; ++b) state[b * width] = 1.0;
  for (int f = 0; f < kFrames; ++f) {
    for (Eigen::Index c = 0; c < state.size(); ++c) state[c] += step(rng);
    if (quaternion)
      for (int b = 0; b < blocks; ++b) state.segment(b * width, width).normalize();
    a.features.row(f) = state;
  }
  return a;
}

const Aspects& synthetic_aspects() {
  static const Aspects aspects = [] {
    Aspects s;
    s.frames.resize(kFrames);
    s.aspects = {random_aspect(AspectKind::kPositions, 31, 3, false, 1),
                 random_aspect(AspectKind::kAngles, 17, 4, true, 2),
                 random_aspect(AspectKind::kVelocities, 31, 3, false, 3),
                 random_aspect(AspectKind::kAngularSpeeds, 18, 1, false, 4)};
    return s;
  }();
  return aspects;
}

const Clip& real_clip() {
  static const Clip clip = load_clip(SYNOPSIS_SOURCE_DIR "/tests/data/mocap/cmu_01_01_playground_forward_jumps.bvh");
  return clip;
}

AspectOptions two_thousand_frames(const Clip& clip) {
  AspectOptions options;
  options.analysis_rate = clip.motion.frame_rate() * kFrames / (clip.motion.frame_count - 1);
  return options;
}

void BM_AffinitySynthetic(benchmark::State& state) {
  set_thread_count(static_cast<int>(state.range(0)));
  const Aspects& aspects = synthetic_aspects();
  for (auto _ : state) benchmark::DoNotOptimize(affinity_matrices(aspects));
  set_thread_count(0);
}
BENCHMARK(BM_AffinitySynthetic)->Arg(1)->Arg(2)->Unit(benchmark::kMillisecond)->UseRealTime();

void BM_AspectsReal(benchmark::State& state) {
  set_thread_count(static_cast<int>(state.range(0)));
  const Clip& clip = real_clip();
  const AspectOptions options = two_thousand_frames(clip);
  int frames = 0;
  for (auto _ : state) frames = compute_aspects(clip.skeleton, clip.motion, options).frame_count();
  state.counters["frames"] = frames;
  set_thread_count(0);
}
BENCHMARK(BM_AspectsReal)->Arg(1)->Arg(2)->Unit(benchmark::kMillisecond)->UseRealTime();

void BM_AspectsAndAffinityReal(benchmark::State& state) {
  set_thread_count(static_cast<int>(state.range(0)));
  const Clip& clip = real_clip();
  const AspectOptions options = two_thousand_frames(clip);
  for (auto _ : state)
    benchmark::DoNotOptimize(affinity_matrices(compute_aspects(clip.skeleton, clip.motion, options)));
  set_thread_count(0);
}
BENCHMARK(BM_AspectsAndAffinityReal)->Arg(1)->Arg(2)->Unit(benchmark::kMillisecond)->UseRealTime();

}  // namespace
}  // namespace synopsis

BENCHMARK_MAIN();
