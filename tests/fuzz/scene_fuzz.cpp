// libFuzzer target for scene files (docs/sim.md): a scene or errors naming the line, never a
// crash. Object files it names are read from sim/objects (the in-tree library).
#include "agarre/sim/scene.hpp"
#include "fuzz_support.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  const auto load = agarre::sim::parse_scene(text, "fuzz-scene.xml", AGARRE_FUZZ_SCENE_DIR);
  agarre::fuzz::require_value_xor_errors(load.scene.has_value(), load.errors);
  return 0;
}
