// Annotation JSON (tests/annotations/*.json) -> Annotations.
#include "fuzz_input.h"
#include "pipeline/evaluation.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  synopsis::fuzz::accept(
      [&] { synopsis::parse_annotations("tests/annotations/fuzz.json", synopsis::fuzz::text_of(data, size)); });
  return 0;
}
