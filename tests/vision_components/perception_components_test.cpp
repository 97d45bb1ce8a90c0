// The perception filters as components (thesis §4.2): binarize -> extract -> select on images
// with known answers, the three binarizers behind one interface, the active-sensing loop
// (§7.3), and every kind of bad image, which must give a clear status and never a crash.
#include <catch2/catch.hpp>
#include <opencv2/imgproc.hpp>

#include "agarre/vision/port_types.hpp"
#include "pipeline_fixture.hpp"
#include "test_support.hpp"

namespace {
using namespace agarre;
using namespace agarre::vision;
using agarre::test::output_value;
using agarre::vision::test::LogCapture;
using agarre::vision::test::Pipeline;
using agarre::vision::test::PipelineOptions;

constexpr int kWidth = 640;
constexpr int kHeight = 480;

// A dark 200x120 rectangle at (100, 80) with a 60x40 hole at (150, 110), on a light background.
const cv::Rect kPlate(100, 80, 200, 120);
const cv::Rect kHole(150, 110, 60, 40);

cv::Mat plate_with_hole(cv::Point shift = {0, 0}) {
  cv::Mat image(kHeight, kWidth, CV_8UC1, cv::Scalar(200));
  image(kPlate + shift).setTo(50);
  image(kHole + shift).setTo(200);
  return image;
}

// Centroid of the plate's pixels (pixel centres), holes subtracted, computed by hand.
cv::Point2d plate_centroid(cv::Point shift = {0, 0}) {
  const auto centre = [](cv::Rect r) { return cv::Point2d(r.x + (r.width - 1) / 2.0, r.y + (r.height - 1) / 2.0); };
  const double a1 = kPlate.area(), a2 = kHole.area();
  return (centre(kPlate + shift) * a1 - centre(kHole + shift) * a2) / (a1 - a2);
}

const ObjectDescription* selected(Pipeline& p) { return output_value<ObjectDescription>(p.task(), "select", "object"); }

}  // namespace

TEST_CASE("the pipeline finds a plate with a hole and the window around it", "[perception]") {
  Pipeline p;
  p.cycle(plate_with_hole());
  const double* threshold = output_value<double>(p.task(), "binarize", "threshold");
  REQUIRE(threshold);
  CHECK(*threshold > 50.0);
  CHECK(*threshold < 200.0);
  const ObjectList* list = output_value<ObjectList>(p.task(), "extract", "objects");
  REQUIRE(list);
  CHECK(list->objects.size() == 1);
  const ObjectDescription* object = selected(p);
  REQUIRE(object);
  CHECK(object->holes().size() == 1);
  CHECK(object->moments.area_px2 == Approx(kPlate.area() - kHole.area()));
  CHECK(object->moments.centroid.x == Approx(plate_centroid().x).margin(1e-9));
  CHECK(object->moments.centroid.y == Approx(plate_centroid().y).margin(1e-9));
  CHECK(object->bounding_box == kPlate);
  CHECK_FALSE(object->touches_border);
  const cv::Point2d* centroid = output_value<cv::Point2d>(p.task(), "select", "centroid");
  REQUIRE(centroid);
  CHECK(*centroid == object->moments.centroid);
  // 16 px and a quarter of the box on every side: 16 + 50 across, 16 + 30 down.
  const cv::Rect* roi = output_value<cv::Rect>(p.task(), "select", "roi");
  REQUIRE(roi);
  CHECK(*roi == cv::Rect(100 - 66, 80 - 46, 200 + 132, 120 + 92));
}

TEST_CASE("the three binarizers are interchangeable behind one interface", "[perception]") {
  // A disk of radius 40 with a hole of radius 12: narrower than the adaptive block (101 px).
  cv::Mat image(kHeight, kWidth, CV_8UC1, cv::Scalar(190));
  cv::circle(image, {320, 240}, 40, cv::Scalar(60), cv::FILLED);
  cv::circle(image, {320, 240}, 12, cv::Scalar(190), cv::FILLED);
  double reference_area = 0.0;
  for (const char* type : {"vision.binarize_histogram", "vision.binarize_otsu", "vision.binarize_adaptive"}) {
    INFO(type);
    PipelineOptions options;
    options.binarizer = type;
    // Adaptive thresholds with automatic polarity take the light ring around a dark disk
    // (lighter than its local mean) for the object: say which side is the object.
    options.settings = {{"binarize.polarity", "dark_objects"}};
    Pipeline p(options);
    p.cycle(image);
    const ObjectDescription* object = selected(p);
    REQUIRE(object);
    CHECK(object->holes().size() == 1);
    CHECK(object->moments.centroid.x == Approx(320.0).margin(0.05));
    CHECK(object->moments.centroid.y == Approx(240.0).margin(0.05));
    if (reference_area == 0.0) reference_area = object->moments.area_px2;
    CHECK(object->moments.area_px2 == Approx(reference_area).epsilon(0.02));
    CHECK((output_value<double>(p.task(), "binarize", "threshold") == nullptr) == (std::string(type) == "vision.binarize_adaptive"));
  }
}

TEST_CASE("the selection criteria choose by size and by distance to the reference", "[perception]") {
  cv::Mat image(kHeight, kWidth, CV_8UC1, cv::Scalar(200));
  image(cv::Rect(40, 40, 100, 100)).setTo(40);   // large, far from the centre
  image(cv::Rect(300, 220, 40, 40)).setTo(40);   // small, at the centre
  image(cv::Rect(500, 380, 60, 60)).setTo(40);   // middle-sized
  const auto pick = [&](const char* criterion) {
    PipelineOptions options;
    options.settings = {{"select.criterion", criterion}, {"binarize.polarity", "dark_objects"}};
    Pipeline p(options);
    p.cycle(image);
    const ObjectDescription* object = selected(p);
    REQUIRE(object);
    return object->bounding_box;
  };
  CHECK(pick("largest") == cv::Rect(40, 40, 100, 100));
  CHECK(pick("smallest") == cv::Rect(300, 220, 40, 40));
  CHECK(pick("closest") == cv::Rect(300, 220, 40, 40));
  CHECK(pick("farthest") == cv::Rect(40, 40, 100, 100));

  SECTION("default_reference_px replaces the image centre while the reference has no value") {
    PipelineOptions options;
    options.settings = {{"select.criterion", "closest"},
                        {"binarize.polarity", "dark_objects"},
                        {"select.default_reference_px", "520 400"}};
    Pipeline p(options);
    p.cycle(image);
    REQUIRE(selected(p));
    CHECK(selected(p)->bounding_box == cv::Rect(500, 380, 60, 60));
  }
  SECTION("default_reference_px needs two numbers") {
    PipelineOptions options;
    options.settings = {{"select.criterion", "closest"}, {"select.default_reference_px", "520"}};
    CHECK_THROWS_WITH(Pipeline(options), Catch::Contains("default_reference_px"));
  }
}

TEST_CASE("active sensing: later cycles search only the window around the object", "[perception][roi]") {
  PipelineOptions options;
  options.active_sensing = true;
  Pipeline p(options);
  p.cycle(plate_with_hole());
  const cv::Rect first_window = *output_value<cv::Rect>(p.task(), "select", "roi");
  CHECK(output_value<ObjectList>(p.task(), "extract", "objects")->region == cv::Rect(0, 0, kWidth, kHeight));

  SECTION("the next image is processed inside the window, with the same result") {
    p.cycle(plate_with_hole());
    const ObjectList* list = output_value<ObjectList>(p.task(), "extract", "objects");
    REQUIRE(list);
    CHECK(list->region == first_window);
    CHECK(output_value<Image>(p.task(), "binarize", "binary")->roi == first_window);
    REQUIRE(selected(p));
    CHECK(selected(p)->moments.area_px2 == Approx(kPlate.area() - kHole.area()));
    CHECK(selected(p)->moments.centroid.x == Approx(plate_centroid().x));
  }
  SECTION("the window follows an object that moves less than its margin") {
    const cv::Point shift(30, 20);
    p.cycle(plate_with_hole(shift));
    REQUIRE(selected(p));
    CHECK_FALSE(selected(p)->touches_border);
    CHECK(selected(p)->moments.centroid.x == Approx(plate_centroid(shift).x));
    CHECK(*output_value<cv::Rect>(p.task(), "select", "roi") == first_window + shift);
  }
  SECTION("an object that leaves the window is lost once, then found again in the whole image") {
    cv::Mat moved(kHeight, kWidth, CV_8UC1, cv::Scalar(200));
    moved(cv::Rect(480, 330, 100, 100)).setTo(50);
    p.cycle(moved);  // the window now shows only background: binarization reports one grey level
    CHECK_FALSE(selected(p));
    CHECK(output_value<cv::Rect>(p.task(), "select", "roi") == nullptr);
    p.cycle(moved);  // no window this time: the whole image
    REQUIRE(selected(p));
    CHECK(selected(p)->bounding_box == cv::Rect(480, 330, 100, 100));
  }
}

TEST_CASE("bad images give a clear status, no output and one log line, never a crash", "[perception][bad input]") {
  struct Case {
    const char* what;
    cv::Mat image;
    const char* message;
  };
  const std::vector<Case> cases = {
      {"empty", cv::Mat(), "the image is empty"},
      {"single colour", cv::Mat(kHeight, kWidth, CV_8UC1, cv::Scalar(128)), "every pixel has grey level 128"},
      {"float", cv::Mat(kHeight, kWidth, CV_32FC1, cv::Scalar(0.5)), "not supported"},
      {"16-bit", cv::Mat(kHeight, kWidth, CV_16UC1, cv::Scalar(1000)), "not supported"},
      {"two channels", cv::Mat(kHeight, kWidth, CV_8UC2, cv::Scalar(1, 2)), "not supported"},
      {"huge", cv::Mat(8193, 8193, CV_8UC1, cv::Scalar(0)), "more than max_pixels"},
  };
  for (const Case& c : cases) {
    INFO(c.what);
    LogCapture log;
    Pipeline p;
    p.feeder().send_empty = true;
    for (int i = 0; i < 3; ++i) {
      p.cycle(c.image);
      CHECK(output_value<Image>(p.task(), "binarize", "binary") == nullptr);
      CHECK(output_value<ObjectList>(p.task(), "extract", "objects") == nullptr);
      CHECK(selected(p) == nullptr);
      CHECK(p.executor().failures().empty());
    }
    CHECK(log.count(c.message) == 1);  // reported when it starts, not every cycle
    p.cycle(plate_with_hole());
    CHECK(selected(p));
    CHECK(log.count("recovered after 3 cycle(s)") == 1);
  }
}

TEST_CASE("an image with no object gives an empty list and raises lost only after a sighting", "[perception][bad input]") {
  // Bimodal, but every dark part is a speck smaller than min_object_area (25 px).
  cv::Mat specks(kHeight, kWidth, CV_8UC1, cv::Scalar(200));
  for (int i = 0; i < 400; ++i) specks(cv::Rect(10 + (i % 40) * 15, 10 + (i / 40) * 40, 4, 4)).setTo(40);
  PipelineOptions options;
  options.binarizer = "vision.binarize_otsu";
  options.settings = {{"binarize.polarity", "dark_objects"}};
  Pipeline p(options);
  p.cycle(specks);
  const ObjectList* list = output_value<ObjectList>(p.task(), "extract", "objects");
  REQUIRE(list);  // looked, found nothing: present and empty
  CHECK(list->objects.empty());
  CHECK_FALSE(selected(p));
  CHECK(p.signals().empty());  // nothing was seen before: nothing was lost
  p.cycle(plate_with_hole());
  REQUIRE(selected(p));
  p.cycle(specks);
  CHECK(p.signals() == std::vector<std::string>{"lost: no object qualifies in the region searched"});
  p.cycle(specks);
  CHECK(p.signals().empty());  // once per loss
}

TEST_CASE("an object filling the view is flagged as cut by the border", "[perception][bad input]") {
  cv::Mat image(kHeight, kWidth, CV_8UC1, cv::Scalar(40));
  image(cv::Rect(200, 150, 100, 80)).setTo(220);  // a light hole in a dark object that fills the view
  PipelineOptions options;
  options.settings = {{"binarize.polarity", "dark_objects"}};
  {
    Pipeline p(options);
    p.cycle(image);
    REQUIRE(selected(p));
    CHECK(selected(p)->touches_border);
    CHECK(selected(p)->holes().size() == 1);
  }
  options.settings.push_back({"select.exclude_touching_border", "true"});
  Pipeline p(options);
  p.cycle(image);
  CHECK_FALSE(selected(p));
}
