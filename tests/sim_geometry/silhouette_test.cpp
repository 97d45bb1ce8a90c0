// Silhouette images to polygons with holes (sim/geometry/silhouette).
#include <catch2/catch.hpp>
#include <filesystem>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <set>

#include "agarre/sim/polygon_ops.hpp"
#include "agarre/sim/polygon_validation.hpp"
#include "agarre/sim/silhouette.hpp"
#include "shapes.hpp"

using namespace agarre::sim;

namespace {

cv::Mat plate_with_hole() {
  cv::Mat image(120, 200, CV_8UC1, cv::Scalar(0));
  cv::rectangle(image, cv::Rect(20, 30, 150, 60), cv::Scalar(255), cv::FILLED);  // 150 x 60 px
  cv::rectangle(image, cv::Rect(50, 50, 30, 20), cv::Scalar(0), cv::FILLED);     // 30 x 20 px hole
  return image;
}

PolygonWithHoles traced(const cv::Mat& image, SilhouetteOptions options) {
  const SilhouetteShape result = silhouette_to_polygon(image, options);
  INFO((result.errors.empty() ? std::string() : result.errors.front()));
  REQUIRE(result.shape.has_value());
  return *result.shape;
}

}  // namespace

TEST_CASE("a rectangle with a hole is traced on the pixels' outer edges") {
  SilhouetteOptions options;
  options.metres_per_pixel = 0.001;
  options.simplify_px = 0.0;
  const PolygonWithHoles shape = traced(plate_with_hole(), options);
  CHECK(validate(shape).empty());
  REQUIRE(shape.holes.size() == 1);
  CHECK(shape.outer.size() == 4);
  // The hole's border is 8-connected: its corners are cut by half-pixel diagonals.
  CHECK(area(shape) == Approx((150.0 * 60.0 - 30.0 * 20.0) * 1e-6).epsilon(1e-3));
  // Simplifying by 1 px moves the boundary by at most 1 px.
  options.simplify_px = 1.0;
  CHECK(area(traced(plate_with_hole(), options)) == Approx((150.0 * 60.0 - 30.0 * 20.0) * 1e-6).epsilon(0.01));
  const BoundingBox box = bounding_box(shape.outer);
  CHECK(box.size().x() == Approx(0.150));
  CHECK(box.size().y() == Approx(0.060));
  // y is up: the top image row (row 30) is the largest y.
  CHECK(box.max.y() == Approx(-29.5e-3));
  CHECK(box.min.x() == Approx(19.5e-3));
}

TEST_CASE("the shape is not mirrored") {
  // An L in the image: a vertical bar on the left and a foot to the right at the bottom.
  cv::Mat image(100, 100, CV_8UC1, cv::Scalar(0));
  cv::rectangle(image, cv::Rect(10, 10, 20, 80), cv::Scalar(255), cv::FILLED);
  cv::rectangle(image, cv::Rect(10, 70, 70, 20), cv::Scalar(255), cv::FILLED);
  SilhouetteOptions options;
  options.metres_per_pixel = 1.0;
  const PolygonWithHoles shape = traced(image, options);
  const BoundingBox box = bounding_box(shape.outer);
  // The foot (bottom of the image, low y) reaches far right; the top right is empty.
  CHECK(test::in_material(shape, {box.max.x() - 5.0, box.min.y() + 5.0}));
  CHECK_FALSE(test::in_material(shape, {box.max.x() - 5.0, box.max.y() - 5.0}));
  CHECK(signed_area(shape.outer) > 0.0);
}

TEST_CASE("a dark object on a light background is inverted automatically") {
  SilhouetteOptions options;
  options.metres_per_pixel = 0.001;
  options.simplify_px = 0.0;
  const cv::Mat inverted = 255 - plate_with_hole();
  const PolygonWithHoles shape = traced(inverted, options);
  CHECK(area(shape) == Approx((150.0 * 60.0 - 30.0 * 20.0) * 1e-6).epsilon(1e-3));
}

TEST_CASE("the largest component is kept and tiny holes are dropped") {
  cv::Mat image = plate_with_hole();
  cv::rectangle(image, cv::Rect(180, 5, 10, 10), cv::Scalar(255), cv::FILLED);  // a speck
  cv::rectangle(image, cv::Rect(120, 60, 3, 3), cv::Scalar(0), cv::FILLED);     // a 9 px hole
  SilhouetteOptions options;
  options.longest_side_m = 0.15;
  const SilhouetteShape result = silhouette_to_polygon(image, options);
  REQUIRE(result.shape);
  CHECK(result.shape->holes.size() == 1);
  CHECK(result.dropped_holes == 1);
  CHECK(result.metres_per_pixel == Approx(0.001));
}

TEST_CASE("bad inputs are sentences") {
  SilhouetteOptions options;
  CHECK_FALSE(silhouette_to_polygon(plate_with_hole(), options).errors.empty());  // no scale
  options.metres_per_pixel = 0.001;
  CHECK_FALSE(silhouette_to_polygon(cv::Mat(), options).errors.empty());
  CHECK_FALSE(silhouette_to_polygon(cv::Mat(10, 10, CV_8UC1, cv::Scalar(0)), options).errors.empty());
  const SilhouetteShape missing = load_silhouette("/nonexistent/shape.png", options);
  REQUIRE(missing.errors.size() == 1);
  CHECK(missing.errors.front().find("/nonexistent/shape.png: cannot read") == 0);
}

TEST_CASE("MPEG-7 silhouettes: area is the pixel count times the scale squared within 2 %") {
  const std::filesystem::path dir = SIM_GEOMETRY_MPEG7_DIR;
  if (!std::filesystem::is_directory(dir)) {
    WARN("MPEG-7 silhouettes not found in " << dir << ": test skipped");
    return;
  }
  // One image per class (the "-1" of each), 35 classes.
  std::set<std::filesystem::path> files;
  for (const auto& entry : std::filesystem::directory_iterator(dir)) {
    const std::string name = entry.path().filename().string();
    if (name.size() > 6 && name.substr(name.size() - 6) == "-1.png") files.insert(entry.path());
  }
  REQUIRE(files.size() >= 30);
  SilhouetteOptions options;
  options.longest_side_m = 0.1;
  for (const std::filesystem::path& file : files) {
    INFO(file.filename().string());
    const SilhouetteShape result = load_silhouette(file, options);
    INFO((result.errors.empty() ? std::string() : result.errors.front()));
    REQUIRE(result.shape);
    CHECK(validate(*result.shape).empty());
    const double expected = result.pixel_area * result.metres_per_pixel * result.metres_per_pixel;
    CHECK(area(*result.shape) == Approx(expected).epsilon(0.02));
    CHECK(bounding_box(result.shape->outer).size().maxCoeff() == Approx(0.1).epsilon(0.02));
  }
}
