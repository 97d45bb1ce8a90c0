// Object selection (thesis §4.2.3): by size, or by the distance of the centroid to the image
// centre or to a given point; border objects left out on request; ties and empty lists.
#include <catch2/catch.hpp>

#include "agarre/vision/object_extractor.hpp"
#include "agarre/vision/object_selection.hpp"
#include "ground_truth.hpp"

using namespace agarre::vision;
using namespace agarre::vision::test;

namespace {

// In list (raster) order: a large disk top-left, a medium disk top-right, a rectangle 10 px
// right of the image centre, a small disk bottom-right.
ObjectList four_objects(bool with_border_object = false) {
  cv::Mat binary(480, 640, CV_8UC1, cv::Scalar(0));
  fill_disk(binary, {100, 100}, 60, 255);
  fill_disk(binary, {500, 120}, 30, 255);
  fill_rect(binary, {300, 220, 60, 40}, 255);  // centroid (329.5, 239.5)
  fill_disk(binary, {580, 420}, 10, 255);
  if (with_border_object) fill_rect(binary, {0, 400, 201, 80}, 255);  // the largest, cut by the edge
  ObjectExtractor extractor;
  ObjectList objects;
  REQUIRE(extractor.extract(binary, objects).ok);
  REQUIRE(objects.objects.size() == (with_border_object ? 5u : 4u));
  return objects;
}

std::optional<std::size_t> select(const ObjectList& objects, SelectionCriterion criterion,
                                  std::optional<cv::Point2d> reference = std::nullopt, bool skip_border = false) {
  return select_object(objects, {criterion, skip_border}, reference);
}

}  // namespace

TEST_CASE("the image centre is the middle of the pixel centres", "[selection]") {
  CHECK(image_centre({640, 480}) == cv::Point2d(319.5, 239.5));
  CHECK(image_centre({5, 3}) == cv::Point2d(2, 1));
}

TEST_CASE("largest and smallest objects", "[selection]") {
  const ObjectList objects = four_objects();
  CHECK(select(objects, SelectionCriterion::largest) == 0u);
  CHECK(select(objects, SelectionCriterion::smallest) == 3u);
}

TEST_CASE("closest to and farthest from the image centre", "[selection]") {
  const ObjectList objects = four_objects();
  CHECK(select(objects, SelectionCriterion::closest) == 2u);
  CHECK(select(objects, SelectionCriterion::farthest) == 3u);  // (580, 420) is 317 px away
}

TEST_CASE("closest to and farthest from a given point", "[selection]") {
  const ObjectList objects = four_objects();
  CHECK(select(objects, SelectionCriterion::closest, cv::Point2d(490, 130)) == 1u);
  CHECK(select(objects, SelectionCriterion::farthest, cv::Point2d(580, 420)) == 0u);
  CHECK(select(objects, SelectionCriterion::closest, cv::Point2d(0, 0)) == 0u);
}

TEST_CASE("objects cut by the border can be left out", "[selection]") {
  const ObjectList objects = four_objects(true);
  const auto largest = select(objects, SelectionCriterion::largest);
  REQUIRE(largest);
  CHECK(objects.objects[*largest].touches_border);
  const auto whole = select(objects, SelectionCriterion::largest, std::nullopt, true);
  REQUIRE(whole);
  CHECK_FALSE(objects.objects[*whole].touches_border);
  CHECK(objects.objects[*whole].moments.area_px2 == objects.objects[0].moments.area_px2);
}

TEST_CASE("no object qualifies: nothing is selected", "[selection]") {
  ObjectList empty;
  empty.image_size = {640, 480};
  for (const auto criterion : {SelectionCriterion::largest, SelectionCriterion::smallest, SelectionCriterion::closest,
                               SelectionCriterion::farthest}) {
    CHECK_FALSE(select(empty, criterion));
  }
  ObjectList cut;
  cut.image_size = {640, 480};
  cut.objects.resize(2);
  for (auto& object : cut.objects) object.touches_border = true;
  CHECK_FALSE(select(cut, SelectionCriterion::largest, std::nullopt, true));
  CHECK(select(cut, SelectionCriterion::largest) == 0u);
}

TEST_CASE("ties go to the first object in the list", "[selection]") {
  ObjectList twins;
  twins.image_size = {100, 100};
  twins.objects.resize(3);
  twins.objects[0].moments.area_px2 = 50;
  twins.objects[0].moments.centroid = {40, 40};
  twins.objects[1].moments.area_px2 = 80;
  twins.objects[1].moments.centroid = {79, 79};
  twins.objects[2].moments.area_px2 = 80;
  twins.objects[2].moments.centroid = {20, 79};
  CHECK(select(twins, SelectionCriterion::largest) == 1u);
  CHECK(select(twins, SelectionCriterion::closest, cv::Point2d(49.5, 79)) == 1u);
  CHECK(select(twins, SelectionCriterion::farthest, cv::Point2d(49.5, 49.5)) == 1u);
  CHECK(select(twins, SelectionCriterion::smallest) == 0u);
}
