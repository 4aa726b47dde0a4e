// ASF text -> Skeleton (with an AMC of one frame, so a skeleton without dofs also reaches forward
// kinematics and the summary).
#include "clip_summary_of.h"
#include "fuzz_input.h"
#include "motion/asf_amc.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace synopsis;
  fuzz::accept([&] {
    fuzz::summarize_read(
        parse_asf_amc(fuzz::text_of(data, size), "fuzz.asf", ":FULLY-SPECIFIED\n:DEGREES\n1\n", "one.amc"),
        ClipFormat::kAmc);
  });
  return 0;
}
