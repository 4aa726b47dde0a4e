// embed() as the pipeline calls it, and the scalable scheme against exact SMACOF. Arg = thread
// count.
//   2,000 frames: cmu_01_01 (2,752 frames at 120 fps) analysed at 87.2 fps
//     BM_Embed          rmds with the defaults (2,000 > exact_limit: the scalable scheme), d
//                       automatic; also with clip loading and aspects (BM_LoadAspectsEmbed)
//     BM_ExactRmds      exact non-metric SMACOF (exact_limit raised), d as BM_Embed chose
//     Counters: dims, stress (the run's own report), full_stress (Kruskal stress-1 over all
//     pairs of the four normalised matrices, the same measure for both), iterations.
//   20,000 frames: the nine development clips analysed at their full 120 fps (14,895 frames),
//     then the first ones again to 20,000: poses recur, as in a long session
//     BM_Scalable20000  rmds with the defaults
// Peak memory: run one benchmark under /usr/bin/time -v, e.g.
//   /usr/bin/time -v embedding_bench --benchmark_filter=BM_Scalable20000/2
#include <benchmark/benchmark.h>
#include <string>
#include <vector>

#include "embedding/dimension.h"
#include "embedding/embedding.h"
#include "motion/clip.h"
#include "util/parallel.h"

namespace synopsis {
namespace {

constexpr int kFrames = 2000;
const std::string kMocap = SYNOPSIS_SOURCE_DIR "/tests/data/mocap/";

Aspects two_thousand_frames() {
  const Clip clip = load_clip(kMocap + "cmu_01_01_playground_forward_jumps.bvh");
  AspectOptions options;
  options.analysis_rate = clip.motion.frame_rate() * kFrames / (clip.motion.frame_count - 1);
  return compute_aspects(clip.skeleton, clip.motion, options);
}

const Aspects& real_aspects() {
  static const Aspects aspects = two_thousand_frames();
  return aspects;
}

// The four matrices, each over its RMS, as embed() normalises them.
const std::vector<Eigen::MatrixXf>& normalised_matrices() {
  static const std::vector<Eigen::MatrixXf> matrices = [] {
    std::vector<Eigen::MatrixXf> out;
    for (Eigen::MatrixXf& m : affinity_matrices(real_aspects())) {
      const double n = static_cast<double>(m.rows());
      out.push_back(m / static_cast<float>(std::sqrt(m.cast<double>().squaredNorm() / (n * (n - 1.0)))));
    }
    return out;
  }();
  return matrices;
}

void report(benchmark::State& state, const Embedding& e) {
  state.counters["dims"] = e.dims();
  state.counters["stress"] = e.stress.overall.value_or(-1.0);
  state.counters["iterations"] = e.stress.iterations;
  state.counters["full_stress"] = full_fit(normalised_matrices(), e.points, e.method != EmbeddingMethod::kRmds).overall;
}

void BM_Embed(benchmark::State& state) {
  set_thread_count(static_cast<int>(state.range(0)));
  Embedding e;
  for (auto _ : state) e = embed(real_aspects());
  report(state, e);
  set_thread_count(0);
}
BENCHMARK(BM_Embed)->Arg(1)->Arg(2)->Unit(benchmark::kMillisecond)->UseRealTime();

void BM_LoadAspectsEmbed(benchmark::State& state) {
  set_thread_count(static_cast<int>(state.range(0)));
  for (auto _ : state) benchmark::DoNotOptimize(embed(two_thousand_frames()));
  set_thread_count(0);
}
BENCHMARK(BM_LoadAspectsEmbed)->Arg(2)->Unit(benchmark::kMillisecond)->UseRealTime();

void BM_ExactRmds(benchmark::State& state) {
  set_thread_count(static_cast<int>(state.range(0)));
  const EmbeddingOptions options{.dims = embed(real_aspects()).dims(), .exact_limit = kFrames};
  Embedding e;
  for (auto _ : state) e = embed(real_aspects(), options);
  report(state, e);
  set_thread_count(0);
}
BENCHMARK(BM_ExactRmds)->Arg(2)->Iterations(1)->Unit(benchmark::kMillisecond)->UseRealTime();

const Aspects& twenty_thousand_frames() {
  static const Aspects aspects = [] {
    constexpr int kTotal = 20000;
    const std::vector<std::string> files = {"cmu_01_03_playground_climb_hang_swing.bvh",
                                            "cmu_01_01_playground_forward_jumps.bvh",
                                            "cmu_09_12_navigate_walk_forward_backward_sideways.bvh",
                                            "cmu_55_01_dance_whirl.bvh",
                                            "cmu_49_03_jump_up_down_hop_one_foot.bvh",
                                            "cmu_131_04_start_hop_stop.bvh",
                                            "cmu_49_08_cartwheels.bvh",
                                            "cmu_93_06_lindy_hop_dance.bvh",
                                            "cmu_02_01_walk.bvh"};
    AspectOptions every_frame;
    every_frame.analysis_rate = 0.0;
    std::vector<Aspects> parts;
    for (int have = 0; have < kTotal;) {
      const Clip clip = load_clip(kMocap + files[parts.size() % files.size()]);
      parts.push_back(compute_aspects(clip.skeleton, clip.motion, every_frame));
      have += parts.back().frame_count();
    }
    // The CMU skeletons share one joint layout, so the columns line up; blocks (weights) are
    // the first clip's.
    Aspects all = parts[0];
    all.frames.resize(kTotal);
    for (AspectKind kind : kAllAspects) {
      Eigen::MatrixXd& x = all.aspects[static_cast<size_t>(kind)].features;
      x.resize(kTotal, parts[0][kind].features.cols());
      int row = 0;
      for (const Aspects& part : parts) {
        const int take = std::min(part.frame_count(), kTotal - row);
        x.middleRows(row, take) = part[kind].features.topRows(take);
        row += take;
      }
    }
    return all;
  }();
  return aspects;
}

void BM_Scalable20000(benchmark::State& state) {
  set_thread_count(static_cast<int>(state.range(0)));
  const Aspects& aspects = twenty_thousand_frames();
  Embedding e;
  for (auto _ : state) e = embed(aspects);
  state.counters["frames"] = aspects.frame_count();
  state.counters["dims"] = e.dims();
  state.counters["stress"] = e.stress.overall.value_or(-1.0);
  set_thread_count(0);
}
BENCHMARK(BM_Scalable20000)->Arg(1)->Arg(2)->Iterations(1)->Unit(benchmark::kMillisecond)->UseRealTime();

}  // namespace
}  // namespace synopsis

BENCHMARK_MAIN();
