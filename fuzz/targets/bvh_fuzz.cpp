// BVH text -> Skeleton + Motion, then what `synopsis info` computes from it (forward kinematics
// of every frame, the reference-frame detection, the units guess).
#include "fuzz_input.h"
#include "motion/bvh.h"
#include "motion/clip_summary.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace synopsis;
  fuzz::accept([&] {
    BvhData bvh = parse_bvh(fuzz::text_of(data, size), "fuzz.bvh");
    Clip clip;
    clip.path = "fuzz.bvh";
    clip.skeleton = std::move(bvh.skeleton);
    clip.motion = std::move(bvh.motion);
    summarize(clip);
  });
  return 0;
}
