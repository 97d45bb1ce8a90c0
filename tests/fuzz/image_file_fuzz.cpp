// libFuzzer target for image files (plugins/vision/imagefile): the header reader never reads
// past the bytes, and decoding behind the size check never allocates past the limit (run with
// -rss_limit_mb). See docs/fuzzing.md.
#include <opencv2/imgcodecs.hpp>
#include <vector>

#include "agarre/vision/image_header.hpp"
#include "agarre/vision/read_image.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  (void)agarre::vision::declared_image_size(data, size);
  const std::vector<unsigned char> bytes(data, data + size);
  const auto read = agarre::vision::decode_image(bytes, "fuzz-input", cv::IMREAD_GRAYSCALE, 4ull * 1000 * 1000);
  if (read.pixels.empty() == read.error.empty()) __builtin_trap();
  if (!read.pixels.empty() && static_cast<std::uint64_t>(read.pixels.total()) > 4ull * 1000 * 1000) __builtin_trap();
  return 0;
}
