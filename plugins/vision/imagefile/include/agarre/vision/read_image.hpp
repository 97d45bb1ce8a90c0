// Decoding image files behind a size check: the header is read first and an image larger than
// the limit is refused without decoding it (a decompression bomb), with a message naming the
// file. One read of the file: the bytes checked are the bytes decoded.
#pragma once

#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include <opencv2/core.hpp>

namespace agarre::vision {

// 64 megapixels: eight times a 4K frame, far above any camera or silhouette agarre reads.
inline constexpr std::uint64_t kMaxImagePixels = 64ull * 1000 * 1000;

// Why the image in `bytes` (named `file` in messages) may not be decoded, or empty. A format
// whose header is not read here passes only when the bytes are fewer than `max_pixels`.
std::string image_size_refusal(const std::vector<unsigned char>& bytes, const std::string& file, std::uint64_t max_pixels);

struct ReadImage {
  cv::Mat pixels;     // empty on error
  std::string error;  // names the file and why
};

// `flags` as for cv::imread.
ReadImage read_image(const std::filesystem::path& file, int flags, std::uint64_t max_pixels = kMaxImagePixels);
// The same from bytes already read into `bytes` (a sequence reuses its buffer).
ReadImage decode_image(const std::vector<unsigned char>& bytes, const std::string& file, int flags,
                       std::uint64_t max_pixels = kMaxImagePixels);

}  // namespace agarre::vision
