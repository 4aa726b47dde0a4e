// BVH text -> Skeleton + Motion, then what `synopsis info` computes from it.
#include "clip_summary_of.h"
#include "fuzz_input.h"
#include "motion/bvh.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace synopsis;
  fuzz::accept([&] { fuzz::summarize_read(parse_bvh(fuzz::text_of(data, size), "fuzz.bvh"), ClipFormat::kBvh); });
  return 0;
}
