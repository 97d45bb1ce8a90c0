// libFuzzer target for .agrec recordings (docs/recording-format.md): any file is read to its
// end or refused with a message, never a crash, a hang or an allocation past the file's size.
#include <stdexcept>

#include "agarre/host/recording.hpp"
#include "fuzz_support.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string file = agarre::fuzz::as_file(data, size, ".agrec");
  try {
    agarre::RecordingReader reader(file);
    std::size_t n = 0;
    while (reader.next())
      if (++n > size) __builtin_trap();  // each record takes bytes: more records than bytes is a loop
  } catch (const std::exception& e) {
    if (std::string(e.what()).empty()) __builtin_trap();
  }
  return 0;
}
