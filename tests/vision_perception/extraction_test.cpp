// Object extraction (thesis §4.2.2, §4.2.4, §4.5) on binary images with known objects:
// grouping of holes, order, orientation, sampling, indexing, smoothing, the minimum-area
// filter, border flags, regions of interest and buffer reuse; silhouette moments against the
// connected components, including random shapes.
#include <algorithm>
#include <cmath>

#include <catch2/catch.hpp>
#include <opencv2/imgproc.hpp>

#include "agarre/vision/object_extractor.hpp"
#include "ground_truth.hpp"

using namespace agarre::vision;
using namespace agarre::vision::test;

namespace {

struct Scene {
  cv::Mat binary;                // what the extractor sees
  std::vector<cv::Mat> objects;  // each expected object's silhouette, in the expected order
  std::vector<int> holes;        // and its number of holes
};

// A plate with two holes, a disk with a hole too small to keep, a square cut by the right
// edge, a ring with an island in its hole, and specks around the minimum area.
Scene scene() {
  const cv::Size size(640, 480);
  Scene s;
  s.binary = cv::Mat(size, CV_8UC1, cv::Scalar(0));
  const auto add = [&](int holes, auto draw) {
    cv::Mat mask(size, CV_8UC1, cv::Scalar(0));
    draw(mask);
    s.binary |= mask;
    s.objects.push_back(mask);
    s.holes.push_back(holes);
  };
  add(2, [](cv::Mat& m) {
    fill_rect(m, {40, 30, 160, 100}, 255);
    fill_rect(m, {60, 50, 30, 30}, 0);
    fill_rect(m, {120, 60, 50, 40}, 0);
  });
  add(0, [](cv::Mat& m) { fill_disk(m, {400, 100}, 50, 255); });  // its 2x2 hole is cut below
  add(0, [](cv::Mat& m) { fill_rect(m, {580, 200, 60, 60}, 255); });
  add(1, [](cv::Mat& m) {
    fill_disk(m, {300, 340}, 80, 255);
    fill_disk(m, {300, 340}, 40, 0);
  });
  add(0, [](cv::Mat& m) { fill_disk(m, {300, 340}, 15, 255); });
  add(0, [](cv::Mat& m) { fill_rect(m, {10, 450, 5, 5}, 255); });  // 25 pixels: kept
  fill_rect(s.binary, {400, 100, 2, 2}, 0);   // a 4-pixel hole: dropped, counted as object
  fill_rect(s.binary, {30, 450, 4, 6}, 255);  // 24 pixels: dropped
  fill_rect(s.binary, {600, 400, 3, 3}, 255); // 9 pixels: dropped
  return s;
}

ExtractionParams raw_contours() {
  ExtractionParams p;
  p.smoothing_sigma = 0.0;
  return p;
}

void check_moments(const SilhouetteMoments& ours, const cv::Mat& mask) {
  const cv::Moments cv_moments = cv::moments(mask, true);
  const double scale = cv_moments.mu20 + cv_moments.mu02;
  CHECK(ours.area_px2 == cv_moments.m00);
  CHECK(ours.centroid.x == Approx(cv_moments.m10 / cv_moments.m00).epsilon(1e-12));
  CHECK(ours.centroid.y == Approx(cv_moments.m01 / cv_moments.m00).epsilon(1e-12));
  CHECK(ours.mu20 == Approx(cv_moments.mu20).margin(1e-9 * scale));
  CHECK(ours.mu11 == Approx(cv_moments.mu11).margin(1e-9 * scale));
  CHECK(ours.mu02 == Approx(cv_moments.mu02).margin(1e-9 * scale));
}

}  // namespace

TEST_CASE("objects are found with their holes, in raster order, with exact silhouettes", "[extraction]") {
  const Scene s = scene();
  ObjectExtractor extractor;
  ObjectList objects;
  const ExtractionResult r = extractor.extract(s.binary, objects);
  REQUIRE(r.ok);
  CHECK(r.status == ExtractionStatus::ok);
  CHECK(r.reason.empty());
  CHECK(objects.image_size == cv::Size(640, 480));
  CHECK(objects.region == cv::Rect(0, 0, 640, 480));
  REQUIRE(objects.objects.size() == s.objects.size());
  for (std::size_t i = 0; i < s.objects.size(); ++i) {
    INFO("object " << i);
    const ObjectDescription& object = objects.objects[i];
    REQUIRE(static_cast<int>(object.holes().size()) == s.holes[i]);
    CHECK_FALSE(object.external().internal);
    for (const Contour& hole : object.holes()) CHECK(hole.internal);
    CHECK(object.bounding_box == cv::boundingRect(s.objects[i]));
    CHECK(object.touches_border == (i == 2));
    check_moments(object.moments, s.objects[i]);
  }
}

TEST_CASE("every contour runs clockwise from its first pixel in raster order", "[extraction]") {
  const Scene s = scene();
  ObjectExtractor extractor(raw_contours());
  ObjectList objects;
  REQUIRE(extractor.extract(s.binary, objects).ok);
  const auto object_pixel = [&](cv::Point2d p) { return s.binary.at<std::uint8_t>(cv::Point(p)) != 0; };
  for (const ObjectDescription& object : objects.objects) {
    for (const Contour& contour : object.contours) {
      CHECK(is_clockwise(contour));
      const auto first = std::min_element(contour.points.begin(), contour.points.end(),
                                          [](auto a, auto b) { return a.y < b.y || (a.y == b.y && a.x < b.x); });
      CHECK(first == contour.points.begin());
      // Contours are chains of object pixels; from the first pixel in raster order the next
      // one is to its right or below it.
      for (const auto& p : contour.points) CHECK(object_pixel(p));
      const cv::Point2d step = contour.points[1] - contour.points[0];
      CHECK(step.y >= 0);
      CHECK((step.x > 0 || step.y > 0));
    }
  }
  // Along the plate's straight top edges the way is to the right, with the object below for
  // the external contour (on the right of the way) and the hole below for a hole (on the left).
  for (const Contour& contour : objects.objects[0].contours) {
    const cv::Point2d second = contour.points[1];
    CHECK(second - contour.points[0] == cv::Point2d(1, 0));
    CHECK(object_pixel(second + cv::Point2d(0, 1)) == !contour.internal);
  }
  const Contour& plate = objects.objects[0].external();
  CHECK(plate.points[0] == cv::Point2d(40, 30));
  CHECK(plate.points[1] == cv::Point2d(41, 30));
  CHECK(plate.points.back() == cv::Point2d(40, 31));  // closing up the left side
}

TEST_CASE("m-sampling gives ceil(n / m) reference points and both indexings agree everywhere", "[extraction]") {
  const Scene s = scene();
  for (const int m : {1, 3, 4}) {
    INFO("m = " << m);
    ExtractionParams params;
    params.m = m;
    ObjectExtractor extractor(params);
    ObjectList objects;
    REQUIRE(extractor.extract(s.binary, objects).ok);
    for (const ObjectDescription& object : objects.objects) {
      for (int c = 0; c < static_cast<int>(object.contours.size()); ++c) {
        const Contour& contour = object.contours[static_cast<std::size_t>(c)];
        CHECK(contour.reference_count() == (contour.point_count() + m - 1) / m);
        CHECK(has_valid_references(contour));
        for (int p = 0; p < contour.point_count(); ++p) {
          const auto rrp = to_rrp(object, {c, p});
          REQUIRE(rrp);
          CHECK(rrp->contour == c);
          CHECK(rrp->ref == p / m);
          CHECK(rrp->interp == p % m);
          CHECK(to_location(object, *rrp) == LocationCoord{c, p});
        }
        for (int r = 0; r < contour.reference_count(); ++r) {
          for (int i = 0; i < contour.reference_span(r); ++i) {
            const auto location = to_location(object, {c, r, i});
            REQUIRE(location);
            CHECK(to_rrp(object, *location) == RrpCoord{c, r, i});
          }
          CHECK(point_at(object, *to_location(object, {c, r, 0})) == contour.reference_point(r));
        }
      }
      const int contours = static_cast<int>(object.contours.size());
      CHECK_FALSE(to_rrp(object, {contours, 0}));
      CHECK_FALSE(to_location(object, {-1, 0, 0}));
      CHECK_FALSE(point_at(object, {0, object.external().point_count()}));
    }
  }
}

TEST_CASE("smoothing moves each contour point by less than a pixel and keeps the count", "[extraction]") {
  const Scene s = scene();
  ObjectExtractor raw(raw_contours());
  ObjectExtractor smooth;  // sigma = 1 point
  ObjectList raw_objects;
  ObjectList smooth_objects;
  REQUIRE(raw.extract(s.binary, raw_objects).ok);
  REQUIRE(smooth.extract(s.binary, smooth_objects).ok);
  REQUIRE(raw_objects.objects.size() == smooth_objects.objects.size());
  for (std::size_t o = 0; o < raw_objects.objects.size(); ++o) {
    for (std::size_t c = 0; c < raw_objects.objects[o].contours.size(); ++c) {
      const auto& a = raw_objects.objects[o].contours[c].points;
      const auto& b = smooth_objects.objects[o].contours[c].points;
      REQUIRE(a.size() == b.size());
      double moved = 0.0;
      for (std::size_t i = 0; i < a.size(); ++i) moved = std::max(moved, cv::norm(a[i] - b[i]));
      CHECK(moved < 1.0);
      CHECK(moved > 0.1);  // corners are cut
    }
    // The moments are the silhouette's, independent of the contour smoothing.
    CHECK(smooth_objects.objects[o].moments.area_px2 == raw_objects.objects[o].moments.area_px2);
  }
}

TEST_CASE("the minimum areas are parameters", "[extraction]") {
  const Scene s = scene();
  ExtractionParams params;
  params.min_object_area_px = 0.0;
  params.min_hole_area_px = 0.0;
  ObjectExtractor everything(params);
  ObjectList objects;
  REQUIRE(everything.extract(s.binary, objects).ok);
  CHECK(objects.objects.size() == s.objects.size() + 2);  // the two specks
  CHECK(objects.objects[1].holes().size() == 1);          // the disk keeps its 2x2 hole
  CHECK(objects.objects[1].moments.area_px2 == cv::countNonZero(s.objects[1]) - 4);
  params.min_object_area_px = 1000.0;
  ObjectExtractor large_only(params);
  REQUIRE(large_only.extract(s.binary, objects).ok);
  CHECK(objects.objects.size() == 4);  // plate, disk, cut square, ring
  const auto invalid = [](auto change) {
    ExtractionParams p;
    change(p);
    return p;
  };
  CHECK_THROWS_WITH(ObjectExtractor(invalid([](auto& p) { p.m = 0; })), "m must be in [1, 1000], got 0");
  CHECK_THROWS_WITH(ObjectExtractor(invalid([](auto& p) { p.min_object_area_px = -1; })),
                    "min_object_area_px must be at least 0, got -1");
  CHECK_THROWS_WITH(ObjectExtractor(invalid([](auto& p) { p.min_hole_area_px = -2; })),
                    "min_hole_area_px must be at least 0, got -2");
  CHECK_THROWS_WITH(ObjectExtractor(invalid([](auto& p) { p.smoothing_sigma = -0.5; })),
                    "smoothing_sigma must be in [0, 64] contour points, got -0.5");
  CHECK_THROWS_WITH(ObjectExtractor(invalid([](auto& p) { p.max_pixels = 0; })), "max_pixels must be at least 1, got 0");
}

TEST_CASE("a region of interest is searched alone, in full-image coordinates", "[extraction]") {
  const Scene s = scene();
  ObjectExtractor extractor;
  ObjectList whole;
  REQUIRE(extractor.extract(s.binary, whole).ok);
  ObjectList window;
  const cv::Rect roi(100, 20, 380, 150);  // the disk whole, the plate cut
  const ExtractionResult r = extractor.extract(s.binary, roi, window);
  REQUIRE(r.ok);
  CHECK(window.region == roi);
  CHECK(window.image_size == cv::Size(640, 480));
  REQUIRE(window.objects.size() == 2);
  const ObjectDescription& plate = window.objects[0];
  const ObjectDescription& disk = window.objects[1];
  CHECK(plate.touches_border);  // cut by the window: not fully observable
  CHECK(plate.bounding_box == cv::Rect(100, 30, 100, 100));
  CHECK(plate.holes().size() == 1);  // the hole still inside the window
  CHECK_FALSE(disk.touches_border);
  CHECK(disk.moments.centroid == whole.objects[1].moments.centroid);
  CHECK(disk.external().points == whole.objects[1].external().points);

  // A window reaching out of the image is clipped to it.
  REQUIRE(extractor.extract(s.binary, {500, 150, 400, 400}, window).ok);
  CHECK(window.region == cv::Rect(500, 150, 140, 330));
  REQUIRE(window.objects.size() == 1);
  CHECK(window.objects[0].bounding_box == cv::Rect(580, 200, 60, 60));
  CHECK(window.objects[0].touches_border);
}

TEST_CASE("the object buffers are reused when the scene repeats", "[extraction]") {
  const Scene s = scene();
  ObjectExtractor extractor;
  ObjectList objects;
  REQUIRE(extractor.extract(s.binary, objects).ok);
  std::vector<const cv::Point2d*> buffers;
  for (const auto& object : objects.objects)
    for (const auto& contour : object.contours) buffers.push_back(contour.points.data());
  REQUIRE(extractor.extract(s.binary, objects).ok);
  std::size_t i = 0;
  for (const auto& object : objects.objects)
    for (const auto& contour : object.contours) CHECK(contour.points.data() == buffers[i++]);
  // Copy-assigning into a list of the same shape keeps the target's buffers too.
  ObjectList copy = objects;
  const cv::Point2d* target = copy.objects[0].external().points.data();
  copy = objects;
  CHECK(copy.objects[0].external().points.data() == target);
}

TEST_CASE("objects one pixel wide get exact moments too", "[extraction]") {
  cv::Mat binary(60, 80, CV_8UC1, cv::Scalar(0));
  cv::line(binary, {5, 5}, {40, 5}, 255);          // horizontal
  cv::line(binary, {5, 12}, {30, 37}, 255);        // diagonal
  cv::line(binary, {50, 10}, {70, 10}, 255);       // a T
  cv::line(binary, {60, 10}, {60, 30}, 255);
  cv::line(binary, {45, 45}, {75, 45}, 255);       // a cross
  cv::line(binary, {60, 38}, {60, 55}, 255);
  binary.at<std::uint8_t>(55, 5) = 255;            // a lone pixel
  binary.at<std::uint8_t>(55, 10) = 255;           // two pixels, diagonal
  binary.at<std::uint8_t>(56, 11) = 255;
  fill_rect(binary, {15, 45, 10, 10}, 255);        // a square with a one-pixel tail
  cv::line(binary, {24, 50}, {35, 50}, 255);
  ExtractionParams params = raw_contours();
  params.min_object_area_px = 0.0;
  ObjectExtractor extractor(params);
  ObjectList objects;
  REQUIRE(extractor.extract(binary, objects).ok);
  REQUIRE(objects.objects.size() == 7);
  for (const ObjectDescription& object : objects.objects) {
    INFO("object at " << object.bounding_box);
    check_moments(object.moments, component_at(binary, cv::Point(object.external().points[0])));
  }
}

TEST_CASE("random shapes: every object's moments are its connected component's", "[extraction]") {
  // Smoothed noise thresholded at its median: irregular objects, holes within holes, islands,
  // thin bridges and single pixels (blur 0), all compared with OpenCV's labelling.
  for (const double blur : {0.0, 1.0, 3.0}) {
    for (std::uint64_t seed = 1; seed <= 4; ++seed) {
      INFO("blur " << blur << ", seed " << seed);
      cv::Mat noise(120, 160, CV_32FC1);
      cv::RNG rng(seed);
      rng.fill(noise, cv::RNG::UNIFORM, 0.0, 1.0);
      if (blur > 0.0) cv::GaussianBlur(noise, noise, cv::Size(0, 0), blur);
      cv::Mat sorted = noise.reshape(1, 1).clone();
      cv::sort(sorted, sorted, cv::SORT_EVERY_ROW | cv::SORT_ASCENDING);
      const cv::Mat binary = noise > sorted.at<float>(static_cast<int>(sorted.total() / 2));

      ExtractionParams params = raw_contours();  // the first point is then a pixel of the object
      params.min_object_area_px = 0.0;
      params.min_hole_area_px = 0.0;
      ObjectExtractor extractor(params);
      ObjectList objects;
      REQUIRE(extractor.extract(binary, objects).ok);
      cv::Mat labels;
      const int components = cv::connectedComponents(binary, labels, 8, CV_32S) - 1;
      REQUIRE(static_cast<int>(objects.objects.size()) == components);
      double area = 0.0;
      for (const ObjectDescription& object : objects.objects) {
        const cv::Point start(object.external().points[0]);
        check_moments(object.moments, labels == labels.at<int>(start));
        area += object.moments.area_px2;
      }
      CHECK(area == cv::countNonZero(binary));  // holes kept, islands objects of their own
    }
  }
}
