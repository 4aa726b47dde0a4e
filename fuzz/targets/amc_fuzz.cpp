// AMC text with CMU subject 131's skeleton -> Motion, then the clip summary.
#include "fuzz_input.h"
#include "motion/asf_amc.h"
#include "motion/clip_summary.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace synopsis;
  static const std::string asf = fuzz::repository_file("tests/data/mocap/cmu_131.asf");
  fuzz::accept([&] {
    AsfAmcData asf_amc = parse_asf_amc(asf, "cmu_131.asf", fuzz::text_of(data, size), "fuzz.amc");
    Clip clip;
    clip.path = "fuzz.amc";
    clip.format = ClipFormat::kAmc;
    clip.skeleton = std::move(asf_amc.skeleton);
    clip.motion = std::move(asf_amc.motion);
    summarize(clip);
  });
  return 0;
}
