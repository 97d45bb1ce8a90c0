// Bad input to the binarizers and the extractor: empty, wrong type, too large, single
// colour, noise only, no object, object everywhere, windows outside the image. Each gives a
// status and a sentence, never a crash or a made-up result.
#include <memory>

#include <catch2/catch.hpp>

#include "agarre/vision/adaptive_binarizer.hpp"
#include "agarre/vision/histogram_valley_binarizer.hpp"
#include "agarre/vision/object_extractor.hpp"
#include "agarre/vision/otsu_binarizer.hpp"
#include "ground_truth.hpp"

using namespace agarre::vision;
using namespace agarre::vision::test;

namespace {

std::vector<std::unique_ptr<Binarizer>> all_binarizers(std::int64_t max_pixels = default_max_pixels) {
  std::vector<std::unique_ptr<Binarizer>> binarizers;
  binarizers.push_back(std::make_unique<HistogramValleyBinarizer>(HistogramValleyParams{}, Polarity::automatic, max_pixels));
  binarizers.push_back(std::make_unique<OtsuBinarizer>(Polarity::automatic, max_pixels));
  binarizers.push_back(std::make_unique<AdaptiveBinarizer>(AdaptiveParams{}, Polarity::automatic, max_pixels));
  return binarizers;
}

void check_refused(Binarizer& binarizer, const cv::Mat& image, BinarizationStatus status, const std::string& reason,
                   const cv::Rect* roi = nullptr) {
  INFO(binarizer.method());
  cv::Mat binary;
  const BinarizationResult r = roi ? binarizer.binarize(image, binary, *roi) : binarizer.binarize(image, binary);
  CHECK_FALSE(r.ok);
  CHECK(r.status == status);
  CHECK(r.reason == reason);
}

const std::string wrong_grey_type =
    " is not supported: give 8-bit grey (CV_8UC1) or 8-bit BGR/BGRA colour (CV_8UC3, CV_8UC4); scale deeper "
    "images to 8 bits with cv::Mat::convertTo and the sensor's bit depth";

}  // namespace

TEST_CASE("binarizers refuse empty images", "[bad input]") {
  for (auto& b : all_binarizers()) check_refused(*b, cv::Mat(), BinarizationStatus::empty_image, "the image is empty");
}

TEST_CASE("binarizers refuse images that are not 8-bit grey or colour", "[bad input]") {
  for (auto& b : all_binarizers()) {
    check_refused(*b, cv::Mat(20, 20, CV_16UC1, cv::Scalar(1000)), BinarizationStatus::wrong_type,
                  "image type CV_16UC1" + wrong_grey_type);
    check_refused(*b, cv::Mat(20, 20, CV_32FC1, cv::Scalar(0.5)), BinarizationStatus::wrong_type,
                  "image type CV_32FC1" + wrong_grey_type);
    check_refused(*b, cv::Mat(20, 20, CV_8UC2, cv::Scalar(1, 2)), BinarizationStatus::wrong_type,
                  "image type CV_8UC2" + wrong_grey_type);
    const int sizes[] = {4, 4, 4};
    check_refused(*b, cv::Mat(3, sizes, CV_8UC1, cv::Scalar(0)), BinarizationStatus::wrong_type,
                  "the image has 3 dimensions, 2 are needed");
  }
}

TEST_CASE("binarizers refuse images beyond max_pixels", "[bad input]") {
  for (auto& b : all_binarizers(1000)) {
    check_refused(*b, cv::Mat(100, 100, CV_8UC1, cv::Scalar(0)), BinarizationStatus::too_large,
                  "the image has 100x100 pixels, more than max_pixels = 1000");
  }
}

TEST_CASE("a single-colour image is not bimodal", "[bad input]") {
  for (auto& b : all_binarizers()) {
    check_refused(*b, cv::Mat(48, 64, CV_8UC1, cv::Scalar(128)), BinarizationStatus::single_grey_level,
                  "not bimodal: every pixel has grey level 128");
    check_refused(*b, cv::Mat(48, 64, CV_8UC3, cv::Scalar(128, 128, 128)), BinarizationStatus::single_grey_level,
                  "not bimodal: every pixel has grey level 128");
  }
}

TEST_CASE("noise without an object has one mode for the histogram method", "[bad input]") {
  cv::Mat grey(240, 320, CV_8UC1, cv::Scalar(128));
  add_noise(grey, 6.0, 11);
  HistogramValleyBinarizer binarizer;
  cv::Mat binary;
  const BinarizationResult r = binarizer.binarize(grey, binary);
  CHECK_FALSE(r.ok);
  CHECK(r.status == BinarizationStatus::one_mode);
  CHECK_THAT(r.reason, Catch::StartsWith("not bimodal: "));
}

TEST_CASE("binarizers refuse a region of interest outside the image", "[bad input]") {
  const cv::Rect outside(700, 10, 50, 50);
  const cv::Rect flat(10, 10, 0, 20);
  for (auto& b : all_binarizers()) {
    check_refused(*b, cv::Mat(480, 640, CV_8UC1, cv::Scalar(9)), BinarizationStatus::roi_outside_image,
                  "the region of interest (x 700, y 10, 50x50) does not overlap the 640x480 image", &outside);
    check_refused(*b, cv::Mat(480, 640, CV_8UC1, cv::Scalar(9)), BinarizationStatus::roi_outside_image,
                  "the region of interest (x 10, y 10, 0x20) does not overlap the 640x480 image", &flat);
  }
}

TEST_CASE("a large image is processed", "[bad input]") {
  cv::Mat grey(3000, 4000, CV_8UC1, cv::Scalar(210));
  fill_rect(grey, {1000, 800, 1500, 1000}, 40);
  fill_rect(grey, {1500, 1000, 200, 300}, 210);
  HistogramValleyBinarizer binarizer;
  cv::Mat binary;
  REQUIRE(binarizer.binarize(grey, binary).ok);
  ObjectExtractor extractor;
  ObjectList objects;
  REQUIRE(extractor.extract(binary, objects).ok);
  REQUIRE(objects.objects.size() == 1);
  CHECK(objects.objects[0].holes().size() == 1);
  CHECK(objects.objects[0].moments.area_px2 == 1500.0 * 1000 - 200 * 300);
}

TEST_CASE("the extractor refuses bad binary images", "[bad input]") {
  ObjectExtractor extractor;
  ObjectList objects;
  ExtractionResult r = extractor.extract(cv::Mat(), objects);
  CHECK_FALSE(r.ok);
  CHECK(r.status == ExtractionStatus::empty_image);
  CHECK(r.reason == "the image is empty");

  r = extractor.extract(cv::Mat(10, 10, CV_8UC3, cv::Scalar::all(255)), objects);
  CHECK(r.status == ExtractionStatus::wrong_type);
  CHECK(r.reason ==
        "binary image type CV_8UC3 is not supported: give an 8-bit single-channel image (CV_8UC1), non-zero "
        "for object pixels");
  r = extractor.extract(cv::Mat(10, 10, CV_16UC1, cv::Scalar(1)), objects);
  CHECK(r.status == ExtractionStatus::wrong_type);

  ExtractionParams small;
  small.max_pixels = 99;
  ObjectExtractor limited(small);
  r = limited.extract(cv::Mat(10, 10, CV_8UC1, cv::Scalar(0)), objects);
  CHECK(r.status == ExtractionStatus::too_large);
  CHECK(r.reason == "the image has 10x10 pixels, more than max_pixels = 99");

  r = extractor.extract(cv::Mat(480, 640, CV_8UC1, cv::Scalar(0)), {700, 10, 50, 50}, objects);
  CHECK(r.status == ExtractionStatus::roi_outside_image);
  CHECK(r.reason == "the region of interest (x 700, y 10, 50x50) does not overlap the 640x480 image");
}

TEST_CASE("no object and object everywhere are statuses, not objects", "[bad input]") {
  ObjectExtractor extractor;
  ObjectList objects;
  cv::Mat binary(48, 64, CV_8UC1, cv::Scalar(0));
  fill_rect(binary, {20, 20, 30, 20}, 255);
  REQUIRE(extractor.extract(binary, objects).ok);
  REQUIRE(objects.objects.size() == 1);

  ExtractionResult r = extractor.extract(cv::Mat(48, 64, CV_8UC1, cv::Scalar(0)), objects);
  CHECK_FALSE(r.ok);
  CHECK(r.status == ExtractionStatus::no_object);
  CHECK(r.reason == "no object of at least 25 pixels in the region (x 0, y 0, 64x48)");
  CHECK(objects.objects.empty());

  cv::Mat specks(48, 64, CV_8UC1, cv::Scalar(0));
  fill_rect(specks, {5, 5, 3, 3}, 255);
  fill_rect(specks, {30, 30, 4, 4}, 255);
  r = extractor.extract(specks, objects);
  CHECK(r.status == ExtractionStatus::no_object);

  r = extractor.extract(cv::Mat(48, 64, CV_8UC1, cv::Scalar(255)), objects);
  CHECK_FALSE(r.ok);
  CHECK(r.status == ExtractionStatus::object_everywhere);
  CHECK(r.reason ==
        "every pixel of the region (x 0, y 0, 64x48) is object: there is no background to separate objects "
        "from (check the binarization polarity)");
  CHECK(objects.objects.empty());

  // A window entirely inside an object is all object too.
  r = extractor.extract(binary, {25, 22, 10, 10}, objects);
  CHECK(r.status == ExtractionStatus::object_everywhere);
  CHECK(r.reason ==
        "every pixel of the region (x 25, y 22, 10x10) is object: there is no background to separate objects "
        "from (check the binarization polarity)");
  // An object filling the image except for a hole is an object.
  cv::Mat holed(48, 64, CV_8UC1, cv::Scalar(255));
  fill_rect(holed, {20, 20, 10, 10}, 0);
  REQUIRE(extractor.extract(holed, objects).ok);
  CHECK(objects.objects[0].touches_border);
  CHECK(objects.objects[0].holes().size() == 1);
}
