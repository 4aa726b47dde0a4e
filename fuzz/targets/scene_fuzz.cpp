// Scene JSON (scenes/*.json) -> SceneSpec.
#include "fuzz_input.h"
#include "scene/scene_file.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  synopsis::fuzz::accept([&] { synopsis::parse_scene("scenes/fuzz.json", synopsis::fuzz::text_of(data, size)); });
  return 0;
}
