// Layout JSON (layout/*.json) -> PageTemplate, placed on its own page and on a small one, and
// scaled (what the panels style does with a template).
#include "fuzz_input.h"
#include "scene/layout_file.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace synopsis;
  fuzz::accept([&] {
    const PageTemplate layout = parse_layout("layout/fuzz.json", fuzz::text_of(data, size));
    place_page(layout, layout.page.width, layout.page.height);
    place_page(scaled_template(layout, 0.3), 320, 180);
  });
  return 0;
}
