// Silhouette moments (thesis §5.2.5) against analytic values: rectangles (exact discrete
// sums), disks, rings and rotated ellipses (the integrals, within the discretisation error),
// and the minimum-inertia axis.
#include <cmath>

#include <catch2/catch.hpp>
#include <opencv2/imgproc.hpp>

#include "agarre/vision/object_extractor.hpp"
#include "ground_truth.hpp"

using namespace agarre::vision;
using namespace agarre::vision::test;

namespace {

const ObjectDescription& only_object(const cv::Mat& binary, ObjectList& objects) {
  ObjectExtractor extractor;
  const ExtractionResult r = extractor.extract(binary, objects);
  REQUIRE(r.ok);
  REQUIRE(objects.objects.size() == 1);
  return objects.objects[0];
}

// Discrete second moment of n consecutive integers about their mean: n (n^2 - 1) / 12.
double spread(double n) { return n * (n * n - 1.0) / 12.0; }

double angle_difference(double a, double b) { return std::remainder(a - b, CV_PI); }  // axes are lines

}  // namespace

TEST_CASE("a rectangle's moments are the exact discrete sums", "[moments]") {
  cv::Mat binary(300, 400, CV_8UC1, cv::Scalar(0));
  const double w = 121;
  const double h = 41;
  fill_rect(binary, {50, 70, 121, 41}, 255);
  ObjectList objects;
  const SilhouetteMoments& m = only_object(binary, objects).moments;
  CHECK(m.area_px2 == w * h);
  CHECK(m.centroid.x == Approx(50 + (w - 1) / 2));
  CHECK(m.centroid.y == Approx(70 + (h - 1) / 2));
  CHECK(m.mu20 == Approx(h * spread(w)));
  CHECK(m.mu02 == Approx(w * spread(h)));
  CHECK(m.mu11 == Approx(0.0).margin(1e-6));
  // The integrals w^3 h / 12 and w h^3 / 12 exceed the sums by w h / 12.
  CHECK(m.mu20 == Approx(w * w * w * h / 12.0 - w * h / 12.0));
  CHECK(m.axes_defined);
  CHECK(m.min_inertia_angle_rad == 0.0);
  CHECK(m.min_inertia_axis == cv::Point2d(1, 0));
  CHECK(m.max_inertia_axis == cv::Point2d(0, 1));
  CHECK(m.inertia_min == Approx(m.mu02));
  CHECK(m.inertia_max == Approx(m.mu20));
}

TEST_CASE("an upright rectangle's minimum-inertia axis is vertical", "[moments]") {
  cv::Mat binary(300, 400, CV_8UC1, cv::Scalar(0));
  fill_rect(binary, {50, 70, 41, 121}, 255);
  ObjectList objects;
  const SilhouetteMoments& m = only_object(binary, objects).moments;
  CHECK(m.min_inertia_angle_rad == Approx(CV_PI / 2));
  CHECK(m.min_inertia_axis.x == Approx(0.0).margin(1e-12));
  CHECK(m.min_inertia_axis.y == Approx(1.0));
  CHECK(m.max_inertia_axis.x == Approx(-1.0));
}

TEST_CASE("a rectangle with a concentric hole subtracts the hole's moments", "[moments]") {
  cv::Mat binary(300, 400, CV_8UC1, cv::Scalar(0));
  fill_rect(binary, {100, 100, 101, 61}, 255);
  fill_rect(binary, {130, 120, 41, 21}, 0);
  ObjectList objects;
  const ObjectDescription& object = only_object(binary, objects);
  REQUIRE(object.holes().size() == 1);
  const SilhouetteMoments& m = object.moments;
  CHECK(m.area_px2 == 101 * 61 - 41 * 21);
  CHECK(m.centroid.x == Approx(150.0));
  CHECK(m.centroid.y == Approx(130.0));
  CHECK(m.mu20 == Approx(61 * spread(101) - 21 * spread(41)));
  CHECK(m.mu02 == Approx(101 * spread(61) - 41 * spread(21)));
}

TEST_CASE("a square's inertia is the same about every axis", "[moments]") {
  cv::Mat binary(200, 200, CV_8UC1, cv::Scalar(0));
  fill_rect(binary, {20, 30, 50, 50}, 255);
  ObjectList objects;
  const SilhouetteMoments& m = only_object(binary, objects).moments;
  CHECK_FALSE(m.axes_defined);
  CHECK(m.min_inertia_angle_rad == 0.0);
  CHECK(m.inertia_min == Approx(m.inertia_max));
}

TEST_CASE("a disk: area pi r^2 and mu20 = mu02 = pi r^4 / 4", "[moments]") {
  const double r = 60.0;
  cv::Mat binary(200, 300, CV_8UC1, cv::Scalar(0));
  fill_disk(binary, {150, 100}, r, 255);
  ObjectList objects;
  const SilhouetteMoments& m = only_object(binary, objects).moments;
  CHECK(m.area_px2 == Approx(CV_PI * r * r).epsilon(0.002));
  CHECK(m.mu20 == Approx(CV_PI * std::pow(r, 4) / 4).epsilon(0.005));
  CHECK(m.mu02 == m.mu20);
  CHECK(m.mu11 == 0.0);
  CHECK(m.centroid == cv::Point2d(150, 100));
  CHECK_FALSE(m.axes_defined);
}

TEST_CASE("a ring: area pi (R^2 - r^2) and mu20 = pi (R^4 - r^4) / 4", "[moments]") {
  const double outer = 80.0;
  const double inner = 40.0;
  cv::Mat binary(240, 320, CV_8UC1, cv::Scalar(0));
  fill_disk(binary, {160, 120}, outer, 255);
  fill_disk(binary, {160, 120}, inner, 0);
  ObjectList objects;
  const ObjectDescription& object = only_object(binary, objects);
  REQUIRE(object.holes().size() == 1);
  const SilhouetteMoments& m = object.moments;
  CHECK(m.area_px2 == Approx(CV_PI * (outer * outer - inner * inner)).epsilon(0.003));
  CHECK(m.mu20 == Approx(CV_PI * (std::pow(outer, 4) - std::pow(inner, 4)) / 4).epsilon(0.005));
  CHECK(m.mu02 == m.mu20);
  CHECK(m.centroid == cv::Point2d(160, 120));
}

TEST_CASE("a rotated ellipse: the minimum-inertia axis is its major axis", "[moments]") {
  const double a = 90.0;
  const double b = 30.0;
  for (const double degrees : {0.0, 30.0, -60.0, 90.0, -45.0, 75.0}) {
    INFO(degrees << " degrees");
    const double angle = degrees * CV_PI / 180.0;
    cv::Mat binary(240, 320, CV_8UC1, cv::Scalar(0));
    fill_ellipse(binary, {160.3, 120.6}, a, b, angle, 255);
    ObjectList objects;
    const SilhouetteMoments& m = only_object(binary, objects).moments;
    CHECK(m.axes_defined);
    CHECK(std::abs(angle_difference(m.min_inertia_angle_rad, angle)) < 0.3 * CV_PI / 180.0);
    CHECK(m.min_inertia_angle_rad > -CV_PI / 2);
    CHECK(m.min_inertia_angle_rad <= CV_PI / 2);
    CHECK(m.area_px2 == Approx(CV_PI * a * b).epsilon(0.005));
    CHECK(m.inertia_min == Approx(CV_PI * a * b * b * b / 4).epsilon(0.01));
    CHECK(m.inertia_max == Approx(CV_PI * a * a * a * b / 4).epsilon(0.01));
    CHECK(m.centroid.x == Approx(160.3).margin(0.05));
    CHECK(m.centroid.y == Approx(120.6).margin(0.05));
    CHECK(m.min_inertia_axis == cv::Point2d(std::cos(m.min_inertia_angle_rad), std::sin(m.min_inertia_angle_rad)));
    CHECK(m.max_inertia_axis.dot(m.min_inertia_axis) == Approx(0.0).margin(1e-12));
    // Turned +90 degrees: clockwise on the screen (v down).
    CHECK(m.min_inertia_axis.cross(m.max_inertia_axis) == Approx(1.0));
  }
}

TEST_CASE("the moments of a mask and of the extracted object agree", "[moments]") {
  cv::Mat binary(240, 320, CV_8UC1, cv::Scalar(0));
  fill_ellipse(binary, {150, 110}, 70, 40, 0.4, 255);
  fill_disk(binary, {170, 100}, 15, 0);
  ObjectList objects;
  const SilhouetteMoments& ours = only_object(binary, objects).moments;
  const SilhouetteMoments mask = silhouette_moments(binary);
  CHECK(ours.area_px2 == mask.area_px2);
  CHECK(ours.centroid.x == Approx(mask.centroid.x).epsilon(1e-12));
  CHECK(ours.centroid.y == Approx(mask.centroid.y).epsilon(1e-12));
  CHECK(ours.mu20 == Approx(mask.mu20).epsilon(1e-10));
  CHECK(ours.mu11 == Approx(mask.mu11).epsilon(1e-10));
  CHECK(ours.mu02 == Approx(mask.mu02).epsilon(1e-10));
  CHECK(ours.min_inertia_angle_rad == Approx(mask.min_inertia_angle_rad).epsilon(1e-10));
  // The origin parameter shifts the centroid only.
  const SilhouetteMoments shifted = silhouette_moments(binary, {10, -5});
  CHECK(shifted.centroid.x == Approx(mask.centroid.x + 10));
  CHECK(shifted.centroid.y == Approx(mask.centroid.y - 5));
  CHECK(shifted.mu20 == mask.mu20);
  CHECK(silhouette_moments(cv::Mat(10, 10, CV_8UC1, cv::Scalar(0))).area_px2 == 0.0);
}
