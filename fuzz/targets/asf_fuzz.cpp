// ASF text -> Skeleton (with an AMC of one frame, so a skeleton without dofs also reaches forward
// kinematics and the summary).
#include "fuzz_input.h"
#include "motion/asf_amc.h"
#include "motion/clip_summary.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace synopsis;
  fuzz::accept([&] {
    AsfAmcData asf_amc = parse_asf_amc(fuzz::text_of(data, size), "fuzz.asf", ":FULLY-SPECIFIED\n:DEGREES\n1\n", "one.amc");
    Clip clip;
    clip.path = "one.amc";
    clip.format = ClipFormat::kAmc;
    clip.skeleton = std::move(asf_amc.skeleton);
    clip.motion = std::move(asf_amc.motion);
    summarize(clip);
  });
  return 0;
}
