#include "agarre/vision/read_image.hpp"

#include <fstream>
#include <opencv2/imgcodecs.hpp>

#include "agarre/vision/image_header.hpp"

namespace agarre::vision {

std::string image_size_refusal(const std::vector<unsigned char>& bytes, const std::string& file, std::uint64_t max_pixels) {
  if (const auto size = declared_image_size(bytes.data(), bytes.size())) {
    if (size->height > 0 && size->width > max_pixels / size->height)
      return "'" + file + "': its " + size->format + " header declares " + std::to_string(size->width) + " x " +
             std::to_string(size->height) + " pixels, more than the limit of " + std::to_string(max_pixels) +
             " (refused before decoding)";
    if (const auto problem = png_chunk_problem(bytes.data(), bytes.size())) return "'" + file + "': " + *problem + " (refused before decoding)";
    return {};
  }
  if (bytes.size() > max_pixels)
    return "'" + file + "': " + std::to_string(bytes.size()) +
           " bytes in a format whose size is not read before decoding (PNG, JPEG, BMP, PNM and TIFF are): refused";
  return {};
}

ReadImage decode_image(const std::vector<unsigned char>& bytes, const std::string& file, int flags, std::uint64_t max_pixels) {
  ReadImage out;
  out.error = image_size_refusal(bytes, file, max_pixels);
  if (!out.error.empty()) return out;
  try {
    if (!bytes.empty()) out.pixels = cv::imdecode(bytes, flags);
  } catch (const cv::Exception& e) {
    out.error = "'" + file + "': OpenCV could not decode it: " + e.what();
    return out;
  }
  if (out.pixels.empty()) out.error = "'" + file + "' is not an image OpenCV can decode";
  return out;
}

ReadImage read_image(const std::filesystem::path& file, int flags, std::uint64_t max_pixels) {
  std::error_code ec;
  const auto length = std::filesystem::file_size(file, ec);
  if (ec || !std::filesystem::is_regular_file(file, ec)) return {{}, "'" + file.string() + "' is not a file"};
  // A compressed file is smaller than its pixels: one larger than the limit is not an image to read.
  if (length > 4 * max_pixels) return {{}, "'" + file.string() + "' is " + std::to_string(length) + " bytes: too large to be read"};
  std::vector<unsigned char> bytes(length);
  std::ifstream in(file, std::ios::binary);
  if (!in.read(reinterpret_cast<char*>(bytes.data()), static_cast<std::streamsize>(length)))
    return {{}, "'" + file.string() + "' cannot be read"};
  return decode_image(bytes, file.string(), flags, max_pixels);
}

}  // namespace agarre::vision
