// tracking.bspline_tracker (thesis §4.4, §5.3.1): a light plate on a dark background moved by a
// known similarity from image to image; the spline follows it and carries the grasp given on
// the first image; the contour is lost on an empty image and set up again from the next object.
#include <catch2/catch.hpp>

#include <cmath>
#include <numbers>
#include <string>
#include <vector>

#include <opencv2/imgproc.hpp>

#include "agarre/grasp/grasp_search.hpp"
#include "agarre/grasp/search_summary.hpp"
#include "agarre/types/basic.hpp"
#include "tracking_fixture.hpp"

namespace {
using namespace agarre;
using namespace agarre::tracking::test;

const Wiring kWiring = {{"image", "image"}, {"grasp", "grasp"}, {"object", "object"}};
const cv::Point2d kStart(220, 200);

// The plate at 200 grey levels on 60, blurred a little as a lens would.
cv::Mat grey_plate(cv::Point2d centre, double angle_deg, double scale = 1.0) {
  cv::Mat grey;
  plate_image(centre, angle_deg, scale).convertTo(grey, CV_8UC1, 140.0 / 255.0, 60.0);
  cv::GaussianBlur(grey, grey, cv::Size(5, 5), 1.0);
  return grey;
}

grasp::SelectedGrasp search(const vision::ObjectDescription& object) {
  grasp::GraspSearcher searcher(grasp::SearchParams{});
  grasp::SearchResult result;
  REQUIRE(searcher.search(object, result) == grasp::SearchStatus::ok);
  grasp::SelectedGrasp g;
  grasp::summarize(*result.best, result.candidates.front().evaluation, g);
  return g;
}

std::string status_word(const Rig& rig) {
  const std::string* status = rig.out<std::string>("status");
  return status ? status->substr(0, status->find(':')) : "(absent)";
}

}  // namespace

TEST_CASE("the spline follows a plate moved by a similarity and carries its grasp", "[bspline]") {
  Rig rig("tracking.bspline_tracker", kWiring);
  const vision::ObjectDescription first = plate(kStart, 0.0);
  const grasp::SelectedGrasp given = search(first);
  rig.feed().object = first;
  rig.feed().grasp = given;
  rig.feed().image = grey_plate(kStart, 0.0);
  rig.cycle();
  REQUIRE(status_word(rig) == "new");
  rig.feed().object.reset();
  rig.feed().grasp.reset();

  double worst_px = 0.0;
  for (int i = 1; i <= 8; ++i) {
    const cv::Point2d centre = kStart + cv::Point2d(4.0 * i, -2.0 * i);
    const double angle = 2.0 * i, scale = 1.0 + 0.01 * i;
    rig.feed().image = grey_plate(centre, angle, scale);
    rig.cycle();
    INFO("image " << i << ": " << *rig.out<std::string>("status"));
    REQUIRE(status_word(rig) == "tracked");
    const grasp::SelectedGrasp* g = rig.out<grasp::SelectedGrasp>("grasp");
    REQUIRE(g);
    worst_px = std::max({worst_px, cv::norm(g->point1 - moved(given.point1, kStart, centre, angle, scale)),
                         cv::norm(g->point2 - moved(given.point2, kStart, centre, angle, scale))});
    const std::vector<double>* motion = rig.out<std::vector<double>>("motion");
    REQUIRE(motion);
    REQUIRE(motion->size() == 4);
    CHECK((*motion)[0] == Approx(scale).margin(0.02));
    CHECK((*motion)[1] * 180.0 / std::numbers::pi == Approx(angle).margin(1.0));
  }
  INFO("worst carried grasp point error " << worst_px << " px");
  CHECK(worst_px < 3.0);
  REQUIRE(rig.out<std::vector<double>>("spline"));
  CHECK(rig.out<std::vector<double>>("spline")->size() % 2 == 0);
}

TEST_CASE("the contour is lost on an empty image and set up again from the next object", "[bspline]") {
  Rig rig("tracking.bspline_tracker", kWiring);
  rig.feed().object = plate(kStart, 0.0);
  rig.feed().image = grey_plate(kStart, 0.0);
  rig.cycle();
  REQUIRE(status_word(rig) == "new");
  CHECK_FALSE(rig.out<grasp::SelectedGrasp>("grasp"));  // no grasp given yet
  rig.feed().object.reset();
  rig.feed().image = cv::Mat(400, 480, CV_8UC1, cv::Scalar(60));
  rig.cycle();
  CHECK(status_word(rig) == "lost");
  REQUIRE(rig.signals().size() == 1);
  CHECK_THAT(rig.signals().front(), Catch::StartsWith("lost: "));
  rig.feed().image = grey_plate(kStart, 0.0);
  rig.cycle();
  CHECK(status_word(rig) == "waiting");  // no object to set the spline up from
  rig.feed().object = plate(kStart, 0.0);
  rig.cycle();
  CHECK(status_word(rig) == "new");
}

TEST_CASE("no image gives no outputs", "[bspline]") {
  Rig rig("tracking.bspline_tracker", kWiring);
  rig.feed().object = plate(kStart, 0.0);
  rig.cycle();
  CHECK_FALSE(rig.out<std::string>("status"));
  CHECK_FALSE(rig.out<grasp::SelectedGrasp>("grasp"));
  CHECK_FALSE(rig.out<std::vector<double>>("spline"));
}

TEST_CASE("bad B-spline tracker parameters are refused with the parameter's name", "[bspline]") {
  CHECK_THAT(refusal("tracking.bspline_tracker", "polarity", "sideways"), Catch::Contains("sideways"));
  CHECK_THAT(refusal("tracking.bspline_tracker", "samples", "2"), Catch::Contains("out of range"));
  CHECK_THAT(refusal("tracking.bspline_tracker", "accuracy_px", "0"), Catch::Contains("out of range"));
  CHECK(refusal("tracking.bspline_tracker", "polarity", "dark_to_light").empty());
}
