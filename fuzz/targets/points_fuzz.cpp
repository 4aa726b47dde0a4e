// Reference points text (a rig map's "reference_points" file) -> ReferencePoints.
#include "fuzz_input.h"
#include "rig/obj_rig.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  synopsis::fuzz::accept([&] { synopsis::parse_reference_points("fuzz.txt", synopsis::fuzz::text_of(data, size)); });
  return 0;
}
