// Loading clips: the 4,511-frame cmu_01_03 BVH (3.4 MB) and the 1,086-frame 131_04 ASF/AMC pair,
// parse + build the Skeleton and Motion. Target: well under 0.3 s for cmu_01_03.
#include <benchmark/benchmark.h>

#include "motion/clip.h"
#include "motion/kinematics.h"

namespace synopsis {
namespace {

const std::string kMocap = SYNOPSIS_SOURCE_DIR "/tests/data/mocap/";

void BM_LoadBvh_cmu_01_03(benchmark::State& state) {
  for (auto _ : state) {
    Clip clip = load_clip(kMocap + "cmu_01_03_playground_climb_hang_swing.bvh");
    benchmark::DoNotOptimize(clip.motion.rotations.data());
  }
}
BENCHMARK(BM_LoadBvh_cmu_01_03)->Unit(benchmark::kMillisecond);

void BM_LoadAmc_cmu_131_04(benchmark::State& state) {
  for (auto _ : state) {
    Clip clip = load_clip(kMocap + "cmu_131_04_start_hop_stop.amc");
    benchmark::DoNotOptimize(clip.motion.rotations.data());
  }
}
BENCHMARK(BM_LoadAmc_cmu_131_04)->Unit(benchmark::kMillisecond);

void BM_ForwardKinematics_cmu_01_03(benchmark::State& state) {
  const Clip clip = load_clip(kMocap + "cmu_01_03_playground_climb_hang_swing.bvh");
  for (auto _ : state) benchmark::DoNotOptimize(joint_positions(clip.skeleton, clip.motion).data());
}
BENCHMARK(BM_ForwardKinematics_cmu_01_03)->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace synopsis

BENCHMARK_MAIN();
