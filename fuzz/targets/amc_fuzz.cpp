// AMC text with CMU subject 131's skeleton -> Motion, then the clip summary.
#include "clip_summary_of.h"
#include "fuzz_input.h"
#include "motion/asf_amc.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace synopsis;
  static const std::string asf = fuzz::repository_file("tests/data/mocap/cmu_131.asf");
  fuzz::accept([&] {
    fuzz::summarize_read(parse_asf_amc(asf, "cmu_131.asf", fuzz::text_of(data, size), "fuzz.amc"), ClipFormat::kAmc);
  });
  return 0;
}
