// The three binarizers (thesis §4.2.1) on synthetic images with known object pixels: dark and
// light backgrounds, noise, uneven illumination, regions of interest and colour input.
#include <cmath>
#include <memory>

#include <catch2/catch.hpp>
#include <opencv2/imgproc.hpp>

#include "agarre/vision/adaptive_binarizer.hpp"
#include "agarre/vision/histogram_valley_binarizer.hpp"
#include "agarre/vision/object_extractor.hpp"
#include "agarre/vision/otsu_binarizer.hpp"
#include "ground_truth.hpp"

using namespace agarre::vision;
using agarre::vision::test::add_noise;
using agarre::vision::test::fill_disk;
using agarre::vision::test::fill_rect;

namespace {

// Objects (a plate with a hole and a disk) as a 0/255 mask.
cv::Mat object_mask(cv::Size size = {320, 240}) {
  cv::Mat mask(size, CV_8UC1, cv::Scalar(0));
  fill_rect(mask, {30, 40, 120, 90}, 255);
  fill_rect(mask, {60, 60, 30, 30}, 0);
  fill_disk(mask, {230, 150}, 40, 255);
  return mask;
}

cv::Mat two_level(const cv::Mat& mask, std::uint8_t object, std::uint8_t background) {
  cv::Mat grey(mask.size(), CV_8UC1, cv::Scalar(background));
  grey.setTo(object, mask);
  return grey;
}

int differing_pixels(const cv::Mat& a, const cv::Mat& b) { return cv::countNonZero(a != b); }

}  // namespace

TEST_CASE("histogram valley: dark objects on a light background", "[binarization]") {
  const cv::Mat mask = object_mask();
  HistogramValleyBinarizer binarizer;  // automatic polarity
  cv::Mat binary;
  const BinarizationResult r = binarizer.binarize(two_level(mask, 60, 200), binary);
  REQUIRE(r.ok);
  CHECK(r.reason.empty());
  CHECK(r.status == BinarizationStatus::ok);
  CHECK(r.polarity == Polarity::dark_objects);
  CHECK(r.threshold > 60);
  CHECK(r.threshold < 200);
  CHECK(binarizer.last_analysis().dark_mode == 60);
  CHECK(binarizer.last_analysis().bright_mode == 200);
  CHECK(differing_pixels(binary, mask) == 0);
}

TEST_CASE("histogram valley: light objects on a dark background", "[binarization]") {
  const cv::Mat mask = object_mask();
  HistogramValleyBinarizer binarizer;
  cv::Mat binary;
  const BinarizationResult r = binarizer.binarize(two_level(mask, 220, 40), binary);
  REQUIRE(r.ok);
  CHECK(r.polarity == Polarity::light_objects);
  CHECK(r.threshold > 40);
  CHECK(r.threshold < 220);
  CHECK(differing_pixels(binary, mask) == 0);
}

TEST_CASE("an explicit polarity is applied even when the objects are the majority", "[binarization]") {
  cv::Mat mask(100, 100, CV_8UC1, cv::Scalar(255));
  fill_rect(mask, {0, 0, 30, 100}, 0);  // the object covers 70 % of the view
  const cv::Mat grey = two_level(mask, 50, 210);
  cv::Mat binary;
  HistogramValleyBinarizer automatic;
  REQUIRE(automatic.binarize(grey, binary).ok);
  CHECK(differing_pixels(binary, ~mask) == 0);  // the minority (the background) was taken
  HistogramValleyBinarizer dark({}, Polarity::dark_objects);
  const BinarizationResult r = dark.binarize(grey, binary);
  REQUIRE(r.ok);
  CHECK(r.polarity == Polarity::dark_objects);
  CHECK(differing_pixels(binary, mask) == 0);
}

TEST_CASE("noise: the threshold stays between the grey levels and few pixels are misclassified",
          "[binarization]") {
  const cv::Mat mask = object_mask();
  cv::Mat grey = two_level(mask, 70, 180);
  add_noise(grey, 12.0, 7);
  std::unique_ptr<Binarizer> binarizers[] = {std::make_unique<HistogramValleyBinarizer>(),
                                             std::make_unique<OtsuBinarizer>()};
  for (auto& binarizer : binarizers) {
    INFO(binarizer->method());
    cv::Mat binary;
    const BinarizationResult r = binarizer->binarize(grey, binary);
    REQUIRE(r.ok);
    CHECK(r.threshold > 70 + 12);
    CHECK(r.threshold < 180 - 12);
    // 55 levels from each mode are 4.6 standard deviations: about 2 in a million pixels.
    CHECK(differing_pixels(binary, mask) <= 5);
  }
}

TEST_CASE("moderately uneven illumination: global thresholds still separate the classes", "[binarization]") {
  const cv::Mat mask = object_mask();
  cv::Mat grey(mask.size(), CV_8UC1);
  for (int v = 0; v < grey.rows; ++v) {
    for (int u = 0; u < grey.cols; ++u) {
      const double light = 0.75 + 0.25 * u / (grey.cols - 1.0);  // 75 % to 100 % from left to right
      grey.at<std::uint8_t>(v, u) = cv::saturate_cast<std::uint8_t>(light * (mask.at<std::uint8_t>(v, u) ? 70 : 230));
    }
  }
  double darkest_background = 255;
  double lightest_object = 0;
  cv::minMaxLoc(grey, &darkest_background, nullptr, nullptr, nullptr, ~mask);
  cv::minMaxLoc(grey, nullptr, &lightest_object, nullptr, nullptr, mask);
  std::unique_ptr<Binarizer> binarizers[] = {std::make_unique<HistogramValleyBinarizer>(),
                                             std::make_unique<OtsuBinarizer>()};
  for (auto& binarizer : binarizers) {
    INFO(binarizer->method());
    cv::Mat binary;
    const BinarizationResult r = binarizer->binarize(grey, binary);
    REQUIRE(r.ok);
    CHECK(r.threshold >= lightest_object);
    CHECK(r.threshold < darkest_background);
    CHECK(differing_pixels(binary, mask) == 0);
  }
}

TEST_CASE("strongly uneven illumination: the adaptive binarizer finds every object", "[binarization]") {
  // The background goes from 60 to 240 across the view; each disk is 50 levels darker than
  // the background around it, so the objects on the right are lighter than the background on
  // the left and no global threshold separates them.
  cv::Mat mask(240, 640, CV_8UC1, cv::Scalar(0));
  for (int i = 0; i < 6; ++i) fill_disk(mask, {50.0 + 105.0 * i, 120.0}, 20, 255);
  cv::Mat grey(mask.size(), CV_8UC1);
  for (int v = 0; v < grey.rows; ++v) {
    for (int u = 0; u < grey.cols; ++u) {
      const double background = 60.0 + 180.0 * u / (grey.cols - 1.0);
      grey.at<std::uint8_t>(v, u) = cv::saturate_cast<std::uint8_t>(background - (mask.at<std::uint8_t>(v, u) ? 50 : 0));
    }
  }
  add_noise(grey, 2.0, 3);
  AdaptiveBinarizer adaptive;  // automatic polarity
  cv::Mat binary;
  const BinarizationResult r = adaptive.binarize(grey, binary);
  REQUIRE(r.ok);
  CHECK(std::isnan(r.threshold));
  CHECK(r.polarity == Polarity::dark_objects);
  CHECK(differing_pixels(binary, mask) <= cv::countNonZero(mask) / 200);
  ObjectExtractor extractor;
  ObjectList objects;
  REQUIRE(extractor.extract(binary, objects).ok);
  CHECK(objects.objects.size() == 6);

  // A global threshold merges the dark background on the left with the objects.
  OtsuBinarizer otsu;
  cv::Mat global;
  REQUIRE(otsu.binarize(grey, global).ok);
  CHECK(differing_pixels(global, mask) > cv::countNonZero(mask));
}

TEST_CASE("the adaptive binarizer takes light objects with the offset the other way", "[binarization]") {
  const cv::Mat mask = object_mask({640, 480});
  AdaptiveParams params;
  params.block_size = 201;  // wider than the objects, so that their insides see background
  AdaptiveBinarizer light(params, Polarity::light_objects);
  cv::Mat binary;
  const BinarizationResult r = light.binarize(two_level(mask, 200, 90), binary);
  REQUIRE(r.ok);
  CHECK(r.polarity == Polarity::light_objects);
  CHECK(differing_pixels(binary, mask) == 0);
  CHECK_THROWS_WITH(AdaptiveBinarizer({100, 10.0, LocalMean::box}), "block_size must be odd and at least 3, got 100");
  CHECK_THROWS_WITH(AdaptiveBinarizer({101, -1.0, LocalMean::box}), "offset must be in [0, 255], got -1");
}

TEST_CASE("Otsu with automatic polarity picks the minority class", "[binarization]") {
  const cv::Mat mask = object_mask();
  OtsuBinarizer otsu;
  cv::Mat binary;
  BinarizationResult r = otsu.binarize(two_level(mask, 30, 160), binary);
  REQUIRE(r.ok);
  CHECK(r.polarity == Polarity::dark_objects);
  CHECK(differing_pixels(binary, mask) == 0);
  r = otsu.binarize(two_level(mask, 160, 30), binary);
  REQUIRE(r.ok);
  CHECK(r.polarity == Polarity::light_objects);
  CHECK(differing_pixels(binary, mask) == 0);
}

TEST_CASE("colour images are converted to grey first", "[binarization]") {
  const cv::Mat mask = object_mask();
  const cv::Mat grey = two_level(mask, 60, 200);
  cv::Mat bgr;
  cv::Mat bgra;
  cv::cvtColor(grey, bgr, cv::COLOR_GRAY2BGR);
  cv::cvtColor(grey, bgra, cv::COLOR_GRAY2BGRA);
  HistogramValleyBinarizer binarizer;
  cv::Mat from_grey;
  const double threshold = binarizer.binarize(grey, from_grey).threshold;
  for (const cv::Mat& colour : {bgr, bgra}) {
    cv::Mat binary;
    const BinarizationResult r = binarizer.binarize(colour, binary);
    REQUIRE(r.ok);
    CHECK(r.threshold == threshold);
    CHECK(differing_pixels(binary, from_grey) == 0);
  }
}

TEST_CASE("a region of interest is binarized from its own histogram, the rest left alone", "[binarization]") {
  // Left half: objects at 20 on 100; right half: objects at 150 on 250.
  cv::Mat mask(200, 400, CV_8UC1, cv::Scalar(0));
  fill_disk(mask, {100, 100}, 40, 255);
  fill_disk(mask, {300, 100}, 40, 255);
  cv::Mat grey(mask.size(), CV_8UC1, cv::Scalar(100));
  grey(cv::Rect(200, 0, 200, 200)).setTo(250);
  grey.setTo(20, mask & (grey == 100));
  grey.setTo(150, mask & (grey == 250));
  cv::Mat binary(grey.size(), CV_8UC1, cv::Scalar(77));
  const auto* buffer = binary.data;
  HistogramValleyBinarizer binarizer({}, Polarity::dark_objects);
  const cv::Rect roi(200, 0, 200, 200);
  const BinarizationResult r = binarizer.binarize(grey, binary, roi);
  REQUIRE(r.ok);
  CHECK(r.threshold > 150);
  CHECK(r.threshold < 250);
  CHECK(binary.data == buffer);
  CHECK(differing_pixels(binary(roi), mask(roi)) == 0);
  CHECK(cv::countNonZero(binary(cv::Rect(0, 0, 200, 200)) != 77) == 0);
}

TEST_CASE("the binary buffer is reused while the image size repeats", "[binarization]") {
  const cv::Mat grey = two_level(object_mask(), 60, 200);
  std::unique_ptr<Binarizer> binarizers[] = {std::make_unique<HistogramValleyBinarizer>(),
                                             std::make_unique<OtsuBinarizer>(),
                                             std::make_unique<AdaptiveBinarizer>()};
  for (auto& binarizer : binarizers) {
    INFO(binarizer->method());
    cv::Mat binary;
    REQUIRE(binarizer->binarize(grey, binary).ok);
    const auto* buffer = binary.data;
    REQUIRE(binarizer->binarize(grey, binary).ok);
    CHECK(binary.data == buffer);
    REQUIRE(binarizer->binarize(grey, binary, {10, 10, 200, 200}).ok);
    CHECK(binary.data == buffer);
    cv::Mat larger;
    cv::resize(grey, larger, {640, 480}, 0, 0, cv::INTER_NEAREST);
    REQUIRE(binarizer->binarize(larger, binary).ok);
    CHECK(binary.size() == cv::Size(640, 480));
  }
}
