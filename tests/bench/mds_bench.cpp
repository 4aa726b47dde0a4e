// Non-metric replicated MDS (paper 4.3) on the four real aspect matrices of a 2,000-frame clip,
// d = 6: the classical start, the RMDS, and single-matrix non-metric MDS. Arg = thread count.
//   real: cmu_01_01 (2,752 frames at 120 fps) analysed at 87.2 fps = 2,000 frames
// Counters: iterations, ms_per_iteration (SMACOF alone), stress (Kruskal stress-1, pooled).
//
// `mds_bench --export DIR` runs no benchmark but writes, for sklearn_mds_compare.py, the positions
// matrix (DIR/delta.npy), its classical start (DIR/start.npy), our non-metric MDS from that start
// (DIR/ours.npy), and the wall time (start included), iterations and stress (DIR/ours.json).
#include <benchmark/benchmark.h>
#include <chrono>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <string>

#include "affinity/affinity.h"
#include "embedding/smacof.h"
#include "io/npy.h"
#include "motion/clip.h"
#include "util/parallel.h"

namespace synopsis {
namespace {

constexpr int kFrames = 2000;
constexpr int kDims = 6;

const std::array<Eigen::MatrixXf, kAspectCount>& real_matrices() {
  static const std::array<Eigen::MatrixXf, kAspectCount> matrices = [] {
    const Clip clip = load_clip(SYNOPSIS_SOURCE_DIR "/tests/data/mocap/cmu_01_01_playground_forward_jumps.bvh");
    AspectOptions options;
    options.analysis_rate = clip.motion.frame_rate() * kFrames / (clip.motion.frame_count - 1);
    return affinity_matrices(compute_aspects(clip.skeleton, clip.motion, options));
  }();
  return matrices;
}

// The start the paper's pipeline would take: classical MDS of the mean of the matrices, each
// scaled to a root mean square of 1 so that none dominates by its units.
Eigen::MatrixXd classical_start(std::span<const Eigen::MatrixXf> matrices) {
  Eigen::MatrixXf mean = Eigen::MatrixXf::Zero(matrices[0].rows(), matrices[0].cols());
  for (const Eigen::MatrixXf& m : matrices) mean += m / std::sqrt(m.squaredNorm() / static_cast<float>(m.size()));
  return classical_mds(mean / static_cast<float>(matrices.size()), kDims);
}

double milliseconds_since(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
}

void report(benchmark::State& state, const SmacofResult& r, double smacof_ms) {
  state.counters["iterations"] = r.iterations;
  state.counters["ms_per_iteration"] = smacof_ms / r.iterations;
  state.counters["stress"] = r.stress;
  state.counters["converged"] = r.converged;
}

void BM_ClassicalStartReal(benchmark::State& state) {
  set_thread_count(static_cast<int>(state.range(0)));
  const auto& matrices = real_matrices();
  for (auto _ : state) benchmark::DoNotOptimize(classical_start(matrices));
  set_thread_count(0);
}
BENCHMARK(BM_ClassicalStartReal)->Arg(1)->Arg(2)->Unit(benchmark::kMillisecond)->UseRealTime();

// Start + RMDS, as the pipeline runs them. Args: threads, tolerance 10^-arg.
void BM_RmdsReal(benchmark::State& state) {
  set_thread_count(static_cast<int>(state.range(0)));
  const auto& matrices = real_matrices();
  const SmacofOptions options{.tolerance = std::pow(10.0, -static_cast<double>(state.range(1)))};
  for (auto _ : state) {
    const Eigen::MatrixXd start = classical_start(matrices);
    const auto t0 = std::chrono::steady_clock::now();
    const SmacofResult r = smacof(matrices, start, options);
    report(state, r, milliseconds_since(t0));
  }
  set_thread_count(0);
}
BENCHMARK(BM_RmdsReal)->ArgsProduct({{1, 2}, {4, 6}})->Unit(benchmark::kMillisecond)->UseRealTime();

// One matrix (positions), from its own classical start.
void BM_MdsSingleReal(benchmark::State& state) {
  set_thread_count(static_cast<int>(state.range(0)));
  const std::span<const Eigen::MatrixXf> positions(real_matrices().data(), 1);
  for (auto _ : state) {
    const Eigen::MatrixXd start = classical_mds(positions[0], kDims);
    const auto t0 = std::chrono::steady_clock::now();
    const SmacofResult r = smacof(positions, start, {});
    report(state, r, milliseconds_since(t0));
  }
  set_thread_count(0);
}
BENCHMARK(BM_MdsSingleReal)->Arg(1)->Arg(2)->Unit(benchmark::kMillisecond)->UseRealTime();

int export_comparison(const std::filesystem::path& dir) {
  std::filesystem::create_directories(dir);
  const std::span<const Eigen::MatrixXf> positions(real_matrices().data(), 1);
  write_npy(dir / "delta.npy", positions[0]);
  const auto t0 = std::chrono::steady_clock::now();
  const Eigen::MatrixXd start = classical_mds(positions[0], kDims);
  const double start_ms = milliseconds_since(t0);
  const SmacofResult r = smacof(positions, start, {});
  const double ms = milliseconds_since(t0);
  write_npy(dir / "start.npy", start.cast<float>());
  write_npy(dir / "ours.npy", r.points.cast<float>());
  std::ofstream(dir / "ours.json") << "{\"seconds\": " << ms / 1000 << ", \"start_seconds\": " << start_ms / 1000
                                   << ", \"iterations\": " << r.iterations << ", \"stress\": " << r.stress
                                   << ", \"threads\": " << thread_count() << "}\n";
  std::cout << "wrote " << dir.string() << ": " << ms << " ms, " << r.iterations << " iterations, stress-1 " << r.stress
            << "\n";
  return 0;
}

}  // namespace
}  // namespace synopsis

int main(int argc, char** argv) {
  if (argc == 3 && std::strcmp(argv[1], "--export") == 0) return synopsis::export_comparison(argv[2]);
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
