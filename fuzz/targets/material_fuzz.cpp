// Materials file (materials/*.txt) -> MaterialLibrary, and the look of the first ranks.
#include "fuzz_input.h"
#include "scene/material_file.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace synopsis;
  fuzz::accept([&] {
    const MaterialLibrary library = parse_material_file("fuzz.txt", fuzz::text_of(data, size));
    for (int rank = 1; rank <= 70; ++rank) library.look(rank);
  });
  return 0;
}
