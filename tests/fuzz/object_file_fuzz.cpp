// libFuzzer target for object files (docs/sim.md, "Object library"): an object model or errors
// naming the line, never a crash. The input is a file in /dev/shm, so a <silhouette file> is
// looked up beside it (mostly missing: what is fuzzed is the XML and its numbers).
#include "agarre/sim/object_file.hpp"
#include "fuzz_support.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const auto load = agarre::sim::load_object_file(agarre::fuzz::as_file(data, size, ".xml"));
  agarre::fuzz::require_value_xor_errors(load.model.has_value(), load.errors);
  return 0;
}
