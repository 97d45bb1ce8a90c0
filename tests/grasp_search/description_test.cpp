// The generic grasp description (thesis §5.2.5, table 5.1): coherent location, RRP and relative
// coordinates, round trips, the oriented minimum-inertia axis, invariance under a similarity.
#include <cmath>
#include <numbers>

#include <catch2/catch.hpp>
#include <opencv2/imgproc.hpp>

#include "agarre/grasp/grasp_description.hpp"
#include "agarre/grasp/grasp_search.hpp"
#include "agarre/grasp/object_frame.hpp"
#include "shapes.hpp"

using namespace agarre;
using namespace agarre::grasp;

namespace {

// A bulb at one end of a bar: the mass is skewed towards the bulb, the long tail is the bar.
std::vector<cv::Point> club(cv::Point2d centre, double angle_deg, double scale) {
  const std::vector<cv::Point2d> model{{-100, -40}, {-20, -40}, {-20, -15}, {100, -15},
                                       {100, 15},   {-20, 15},  {-20, 40},  {-100, 40}};
  const double a = angle_deg * std::numbers::pi / 180.0;
  std::vector<cv::Point> vertices;
  for (const cv::Point2d& p : model) {
    const cv::Point2d r(std::cos(a) * p.x - std::sin(a) * p.y, std::sin(a) * p.x + std::cos(a) * p.y);
    vertices.emplace_back(cv::Point(cvRound(centre.x + scale * r.x), cvRound(centre.y + scale * r.y)));
  }
  return vertices;
}

GripperModel gripper() { return {10.0, 0.0, 400.0}; }

}  // namespace

TEST_CASE("the minimum-inertia axis points towards the long tail (positive skewness)", "[description]") {
  const auto object = test::polygon(club({200, 200}, 0.0, 1.0));
  const ObjectFrame frame = object_frame(object);
  CHECK(frame.oriented_by_skewness);
  CHECK(frame.min_axis.x == Approx(1.0).margin(1e-3));  // from the bulb (left) towards the bar's end
  CHECK(frame.max_axis.y == Approx(1.0).margin(1e-3));
  CHECK(third_moment_along(object, frame.centroid, frame.min_axis) > 0.0);
  const auto mirrored = test::polygon(club({200, 200}, 180.0, 1.0));
  CHECK(object_frame(mirrored).min_axis.x == Approx(-1.0).margin(1e-3));
  const auto turned = test::polygon(club({200, 200}, 90.0, 1.0));
  CHECK(object_frame(turned).min_axis.y == Approx(1.0).margin(1e-3));
  // A symmetric rectangle: no skewness, the perception library's axis is kept.
  const auto bar = test::rectangle({100, 150, 200, 60});
  const ObjectFrame bar_frame = object_frame(bar);
  CHECK(!bar_frame.oriented_by_skewness);
  CHECK(bar_frame.min_axis.x == Approx(bar.moments.min_inertia_axis.x));
  CHECK(std::abs(third_moment_along(bar, bar_frame.centroid, bar_frame.min_axis)) <
        1e-3 * bar.moments.area_px2 * std::pow(bar.moments.inertia_max / bar.moments.area_px2, 1.5));
}

TEST_CASE("location, RRP and relative coordinates round-trip for every candidate", "[description]") {
  cv::Mat image = test::blank();
  cv::fillPoly(image, std::vector<std::vector<cv::Point>>{club({200, 200}, 20.0, 1.3)}, 255);
  cv::circle(image, {150, 185}, 15, 0, cv::FILLED);
  const auto object = test::describe(image);
  REQUIRE(object.contours.size() == 2);
  GraspSearcher searcher(test::params_for(400.0));
  SearchResult result;
  REQUIRE(searcher.search(object, result) == SearchStatus::ok);
  REQUIRE(result.candidates.size() >= 3);
  for (const GraspCandidate& c : result.candidates) {
    const auto grasp = GraspDescription::from_location(object, gripper(), c.first, c.second);
    REQUIRE(grasp);
    CHECK(grasp->type() == c.evaluation.type);
    CHECK(grasp->rrp1() == *vision::to_rrp(object, c.first));
    CHECK(grasp->rrp2() == *vision::to_rrp(object, c.second));
    const auto from_rrp = GraspDescription::from_rrp(object, gripper(), grasp->rrp1(), grasp->rrp2());
    REQUIRE(from_rrp);
    CHECK(from_rrp->location1() == c.first);
    CHECK(from_rrp->location2() == c.second);
    const auto from_relative = GraspDescription::from_relative(object, gripper(), grasp->relative());
    REQUIRE(from_relative);
    CHECK(from_relative->location1() == c.first);
    CHECK(from_relative->location2() == c.second);
    CHECK(from_relative->relative().dist_c == Approx(grasp->relative().dist_c).margin(1e-9));
    CHECK(from_relative->relative().angle_w_imin_deg == Approx(grasp->relative().angle_w_imin_deg).margin(1e-9));
  }
}

TEST_CASE("the setters keep every representation coherent", "[description]") {
  const auto object = test::rectangle({100, 100, 200, 80});
  auto grasp = GraspDescription::from_location(object, gripper(), {0, 50}, {0, 300});
  REQUIRE(grasp);
  const auto before = *grasp;
  REQUIRE(grasp->set_rrp(before.rrp2(), before.rrp1()));
  CHECK(grasp->location1() == before.location2());
  CHECK(grasp->location2() == before.location1());
  CHECK(grasp->point1() == before.point2());
  // Swapping the points reverses the grasp line: the angle turns by 180 deg.
  const double turn = std::remainder(grasp->relative().angle_w_imin_deg - before.relative().angle_w_imin_deg, 360.0);
  CHECK(std::abs(turn) == Approx(180.0).margin(1e-9));
  REQUIRE(grasp->set_relative(before.relative()));
  CHECK(grasp->location1() == before.location1());
  CHECK(grasp->rrp2() == before.rrp2());
  // Invalid input: false, and nothing changes.
  CHECK(!grasp->set_location({0, 50}, {0, 50}));
  CHECK(!grasp->set_location({0, 50}, {3, 0}));
  CHECK(!grasp->set_rrp({0, 10000, 0}, {0, 0, 0}));
  CHECK(grasp->location1() == before.location1());
  CHECK(grasp->location2() == before.location2());
  CHECK(!GraspDescription::from_location(object, gripper(), {0, -1}, {0, 3}));
  CHECK(grasp->gripper() == gripper());
  CHECK(grasp->object().contours.size() == object.contours.size());
}

TEST_CASE("a grasp line parallel to the minimum-inertia axis is located on the maximum one", "[description]") {
  const auto object = test::rectangle({100, 100, 200, 60});
  const auto& points = object.external().points;
  int left = 0, right = 0;
  for (int i = 0; i < static_cast<int>(points.size()); ++i) {
    if (std::abs(points[i].y - 129.5) < 0.6 && points[i].x < 150) left = i;
    if (std::abs(points[i].y - 129.5) < 0.6 && points[i].x > 250) right = i;
  }
  auto grasp = GraspDescription::from_location(object, gripper(), {0, left}, {0, right});
  REQUIRE(grasp);
  const auto back = GraspDescription::from_relative(object, gripper(), grasp->relative());
  REQUIRE(back);
  CHECK(back->location1() == grasp->location1());
  CHECK(back->location2() == grasp->location2());
  if (std::abs(points[left].y - points[right].y) < 1e-6) CHECK(grasp->relative().crosses_max_axis);
}

TEST_CASE("the relative description is invariant under rotation, scaling and translation", "[description]") {
  const auto original = test::polygon(club({170, 180}, 0.0, 1.0));
  const auto moved = test::polygon(club({210, 200}, 35.0, 1.4));
  GraspSearcher searcher(test::params_for(400.0));
  SearchResult result;
  REQUIRE(searcher.search(original, result) == SearchStatus::ok);
  const GraspDescription& grasp = *result.best;
  const auto translated = GraspDescription::from_relative(moved, gripper(), grasp.relative());
  REQUIRE(translated);
  // Where the similarity sends the original points.
  const double a = 35.0 * std::numbers::pi / 180.0;
  const auto transform = [&](cv::Point2d p) {
    const cv::Point2d q = (p - cv::Point2d(170, 180)) * 1.4;
    return cv::Point2d(210 + std::cos(a) * q.x - std::sin(a) * q.y, 200 + std::sin(a) * q.x + std::cos(a) * q.y);
  };
  CHECK(cv::norm(translated->point1() - transform(grasp.point1())) < 4.0);
  CHECK(cv::norm(translated->point2() - transform(grasp.point2())) < 4.0);
  CHECK(translated->type() == grasp.type());
}
