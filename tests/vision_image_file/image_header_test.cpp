// The size an image file declares, read from its header, against what OpenCV decodes; and the
// refusal of a decompression bomb before decoding.
#include <catch2/catch.hpp>

#include <filesystem>
#include <fstream>
#include <opencv2/imgcodecs.hpp>

#include "agarre/vision/image_header.hpp"
#include "agarre/vision/read_image.hpp"

using namespace agarre::vision;

namespace {
std::vector<unsigned char> encoded(const std::string& ext, cv::Size size) {
  cv::Mat image(size, CV_8UC1, cv::Scalar(90));
  std::vector<unsigned char> bytes;
  REQUIRE(cv::imencode(ext, image, bytes));
  return bytes;
}
std::string temp_file(const std::string& name, const std::vector<unsigned char>& bytes) {
  const auto path = std::filesystem::temp_directory_path() / ("agarre_image_file_" + name);
  std::ofstream(path, std::ios::binary).write(reinterpret_cast<const char*>(bytes.data()), static_cast<std::streamsize>(bytes.size()));
  return path.string();
}
}  // namespace

TEST_CASE("every format's header gives the size OpenCV decodes", "[image_file]") {
  for (const char* ext : {".png", ".jpg", ".bmp", ".pgm", ".tif"}) {
    INFO(ext);
    const auto bytes = encoded(ext, {37, 23});
    const auto size = declared_image_size(bytes.data(), bytes.size());
    REQUIRE(size);
    CHECK(size->width == 37);
    CHECK(size->height == 23);
    const auto read = read_image(temp_file(std::string("ok") + ext, bytes), cv::IMREAD_GRAYSCALE);
    CHECK(read.error.empty());
    CHECK(read.pixels.size() == cv::Size(37, 23));
  }
}

TEST_CASE("cut, empty or foreign bytes give no size, and never read past the end", "[image_file]") {
  const auto png = encoded(".png", {10, 10});
  for (std::size_t n : {0, 1, 8, 16, 23}) CHECK_FALSE(declared_image_size(png.data(), n));
  const auto jpg = encoded(".jpg", {10, 10});
  for (std::size_t n = 0; n < 40; ++n) {  // each cut inside the markers before the frame header
    const auto size = declared_image_size(jpg.data(), n);
    if (size) CHECK(size->width == 10);
  }
  const std::string text = "hello, not an image";
  CHECK_FALSE(declared_image_size(reinterpret_cast<const unsigned char*>(text.data()), text.size()));
}

TEST_CASE("a decompression bomb is refused from its header, before decoding", "[image_file]") {
  // A PNG signature and IHDR declaring 30000 x 30000 pixels, and nothing else.
  const std::vector<unsigned char> png = {0x89, 'P', 'N', 'G', '\r', '\n', 0x1a, '\n', 0, 0, 0, 13, 'I', 'H', 'D', 'R',
                                          0, 0, 0x75, 0x30, 0, 0, 0x75, 0x30, 8, 0, 0, 0, 0};
  const std::string file = temp_file("bomb.png", png);
  const auto read = read_image(file, cv::IMREAD_GRAYSCALE);
  CHECK(read.pixels.empty());
  CHECK(read.error == "'" + file + "': its PNG header declares 30000 x 30000 pixels, more than the limit of 64000000 (refused before decoding)");
  // The limit is the caller's: a sequence allows only its first frame's size.
  const auto small = encoded(".png", {40, 30});
  CHECK_THAT(image_size_refusal(small, "f.png", 1199), Catch::Contains("declares 40 x 30 pixels, more than the limit of 1199"));
  CHECK(image_size_refusal(small, "f.png", 1200).empty());
  // A JPEG's frame header too.
  auto jpg = encoded(".jpg", {16, 16});
  for (std::size_t i = 2; i + 9 < jpg.size(); ++i)
    if (jpg[i] == 0xFF && jpg[i + 1] == 0xC0) {
      jpg[i + 5] = jpg[i + 6] = jpg[i + 7] = jpg[i + 8] = 0xEA;  // 60138 x 60138
      break;
    }
  CHECK_THAT(image_size_refusal(jpg, "f.jpg", kMaxImagePixels), Catch::Contains("its JPEG header declares 60138 x 60138 pixels"));
}

TEST_CASE("a PNG chunk that claims more bytes than the file holds is refused before decoding", "[image_file]") {
  auto png = encoded(".png", {20, 10});
  // The first chunk after IHDR gets a length of about 1 GB (libpng would allocate it).
  const std::size_t second = 8 + 12 + 13;
  png[second] = 0x3f;
  const auto refusal = image_size_refusal(png, "f.png", kMaxImagePixels);
  CHECK_THAT(refusal, Catch::StartsWith("'f.png': its PNG chunk '"));
  CHECK_THAT(refusal, Catch::Contains("(cut or corrupt) (refused before decoding)"));
  CHECK(image_size_refusal(encoded(".png", {20, 10}), "f.png", kMaxImagePixels).empty());
}

TEST_CASE("a file that is not an image or not a file says so", "[image_file]") {
  CHECK(read_image("/no/such/file.png", cv::IMREAD_GRAYSCALE).error == "'/no/such/file.png' is not a file");
  const std::string text = temp_file("text.png", {'h', 'i'});
  CHECK(read_image(text, cv::IMREAD_GRAYSCALE).error == "'" + text + "' is not an image OpenCV can decode");
}
