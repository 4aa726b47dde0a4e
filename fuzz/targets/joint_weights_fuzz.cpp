// Joint-weights JSON (--weights) -> overrides, applied to the CMU walk's skeleton.
#include "aspects/joint_weights.h"
#include "fuzz_input.h"
#include "motion/bvh.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace synopsis;
  static const Skeleton skeleton =
      parse_bvh(fuzz::repository_file("tests/data/mocap/cmu_02_01_walk.bvh"), "walk.bvh").skeleton;
  fuzz::accept([&] { joint_weights(skeleton, parse_joint_weight_overrides("fuzz.json", fuzz::text_of(data, size))); });
  return 0;
}
