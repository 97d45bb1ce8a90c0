// tracking.grasp_tracker as a component (thesis §5.4, algorithm 5.2): a plate moved by known
// similarities is tracked and its grasp follows the true motion; an object the grasp cannot be
// translated to is searched again; a lost grasp is kept as unstable and `lost` raised once;
// absent objects give absent outputs; the translation is chosen by parameter; bad parameters
// are refused with their names.
#include <catch2/catch.hpp>

#include <cmath>
#include <string>
#include <vector>

#include <opencv2/imgproc.hpp>

#include "tracking_fixture.hpp"

namespace {
using namespace agarre;
using namespace agarre::tracking::test;

const Wiring kWiring = {{"object", "object"}};
const cv::Point2d kStart(200, 200);

std::string status_word(const Rig& rig) {
  const std::string* status = rig.out<std::string>("status");
  return status ? status->substr(0, status->find(':')) : "(absent)";
}

std::size_t count_signals(const std::vector<std::string>& signals, const std::string& name) {
  std::size_t n = 0;
  for (const std::string& s : signals) n += s.rfind(name + ":", 0) == 0 ? 1 : 0;
  return n;
}

vision::ObjectDescription square() {
  cv::Mat binary(400, 400, CV_8UC1, cv::Scalar(0));
  cv::rectangle(binary, cv::Rect(150, 150, 100, 100), cv::Scalar(255), cv::FILLED);
  return describe(binary);
}

// Runs the plate through `steps` similarities from kStart; the largest distance from a tracked
// grasp point to where the true motion takes the first grasp's point, px.
double follow_plate(Rig& rig, int steps, std::vector<std::string>& statuses) {
  rig.feed().object = plate(kStart, 0.0);
  rig.cycle();
  statuses.push_back(status_word(rig));
  REQUIRE(rig.out<grasp::SelectedGrasp>("grasp"));
  const grasp::SelectedGrasp first = *rig.out<grasp::SelectedGrasp>("grasp");
  double worst = 0.0;
  for (int i = 1; i <= steps; ++i) {
    const cv::Point2d centre = kStart + cv::Point2d(6.0 * i, 3.0 * i);
    const double angle = 7.0 * i, scale = 1.0 + 0.03 * i;
    rig.feed().object = plate(centre, angle, scale);
    rig.cycle();
    statuses.push_back(status_word(rig));
    const grasp::SelectedGrasp* g = rig.out<grasp::SelectedGrasp>("grasp");
    REQUIRE(g);
    CHECK(g->evaluation.failing <= 1);
    worst = std::max({worst, cv::norm(g->point1 - moved(first.point1, kStart, centre, angle, scale)),
                      cv::norm(g->point2 - moved(first.point2, kStart, centre, angle, scale))});
  }
  return worst;
}

}  // namespace

TEST_CASE("a plate moved by known similarities is tracked and the grasp follows it", "[grasp_tracker]") {
  for (const char* translation : {"moments", "homography", "bspline"}) {
    Rig rig("tracking.grasp_tracker", kWiring, {{"translation", translation}});
    std::vector<std::string> statuses;
    const double worst_px = follow_plate(rig, 6, statuses);
    INFO(translation << ": worst grasp point error " << worst_px << " px");
    CHECK(worst_px < 4.0);
    CHECK(statuses == std::vector<std::string>{"new", "tracked", "tracked", "tracked", "tracked", "tracked", "tracked"});
    CHECK(rig.signals().empty());
  }
}

TEST_CASE("an object the grasp cannot be translated to gets a new grasp", "[grasp_tracker]") {
  // A square has no minimum-inertia axis: the moments translation fails and the search runs.
  Rig rig("tracking.grasp_tracker", kWiring, {{"translation", "moments"}});
  rig.feed().object = plate(kStart, 0.0);
  rig.cycle();
  REQUIRE(status_word(rig) == "new");
  rig.feed().object = square();
  rig.cycle();
  CHECK(status_word(rig) == "new");
  const grasp::SelectedGrasp* g = rig.out<grasp::SelectedGrasp>("grasp");
  REQUIRE(g);
  CHECK(g->evaluation.opening_px == Approx(99.0).margin(2.0));  // across the square's sides
  CHECK(rig.signals().empty());  // a grasp all along: nothing lost
}

TEST_CASE("a grasp that nothing can replace is kept as unstable and lost is raised once", "[grasp_tracker]") {
  Rig rig("tracking.grasp_tracker", kWiring);
  rig.feed().object = plate(kStart, 0.0);
  rig.cycle();
  rig.feed().object = triangle();  // no grasp on a triangle, and the plate's fails there
  rig.cycle();
  CHECK(status_word(rig) == "unstable");
  REQUIRE(rig.out<grasp::SelectedGrasp>("grasp"));
  CHECK(rig.out<grasp::SelectedGrasp>("grasp")->evaluation.failing > 1);
  REQUIRE(count_signals(rig.signals(), "lost") == 1);
  rig.cycle();
  CHECK(status_word(rig) == "unstable");
  CHECK(rig.signals().empty());  // once per loss
  rig.feed().object = plate(kStart + cv::Point2d(4, 0), 3.0);
  rig.cycle();
  CHECK(status_word(rig) == "tracked");  // the plate's grasp is still the last applied one
}

TEST_CASE("nothing tracked and no grasp found gives status none and no grasp", "[grasp_tracker]") {
  Rig rig("tracking.grasp_tracker", kWiring);
  rig.feed().object = triangle();
  rig.cycle();
  CHECK(status_word(rig) == "none");
  CHECK_FALSE(rig.out<grasp::SelectedGrasp>("grasp"));
  CHECK(rig.signals().empty());  // nothing was held: nothing lost
}

TEST_CASE("no object gives no grasp and no status", "[grasp_tracker]") {
  Rig rig("tracking.grasp_tracker", kWiring);
  rig.cycle();
  CHECK_FALSE(rig.out<grasp::SelectedGrasp>("grasp"));
  CHECK_FALSE(rig.out<std::string>("status"));
  rig.feed().object = plate(kStart, 0.0);
  rig.cycle();
  REQUIRE(rig.out<grasp::SelectedGrasp>("grasp"));
  rig.feed().object.reset();
  rig.cycle();
  CHECK_FALSE(rig.out<grasp::SelectedGrasp>("grasp"));
  CHECK_FALSE(rig.out<std::string>("status"));
  CHECK(rig.signals().empty());
}

TEST_CASE("with max_opening_m the opening limit follows the depth input", "[grasp_tracker]") {
  // 0.1 m at 1 m with f = 666.67 px: 66.7 px. The plate is 160 x 60 px: grasped across it.
  Rig rig("tracking.grasp_tracker", {{"object", "object"}, {"depth_m", "depth_m"}},
          {{"max_opening_m", "0.1"}, {"depth_m", "1.0"}, {"translation", "moments"}});
  rig.feed().object = plate(kStart, 0.0);
  rig.cycle();
  REQUIRE(status_word(rig) == "new");
  REQUIRE(rig.out<grasp::SelectedGrasp>("grasp"));
  CHECK(rig.out<grasp::SelectedGrasp>("grasp")->evaluation.opening_px == Approx(59.0).margin(2.0));
  CHECK(rig.out<grasp::SelectedGrasp>("grasp")->gripper.max_opening_px == Approx(66.667).margin(0.01));

  rig.feed().depth_m = 2.0;  // twice as far: 33 px, narrower than the plate
  rig.cycle();
  CHECK(status_word(rig) == "unstable");
  REQUIRE(rig.out<grasp::SelectedGrasp>("grasp"));
  CHECK_FALSE(rig.out<grasp::SelectedGrasp>("grasp")->evaluation.feasible);

  rig.feed().depth_m = -1.0;  // a bad reconstruction: ignored, the last limit kept
  rig.cycle();
  CHECK(status_word(rig) == "unstable");

  rig.feed().depth_m = 0.5;  // closer: 133 px, the plate's width fits again, its length still not
  rig.cycle();
  CHECK((status_word(rig) == "tracked" || status_word(rig) == "new"));
  REQUIRE(rig.out<grasp::SelectedGrasp>("grasp"));
  CHECK(rig.out<grasp::SelectedGrasp>("grasp")->evaluation.feasible);
  CHECK(rig.out<grasp::SelectedGrasp>("grasp")->evaluation.opening_px < 70.0);
  CHECK(rig.out<grasp::SelectedGrasp>("grasp")->gripper.max_opening_px == Approx(133.33).margin(0.01));
}

TEST_CASE("with facing_point_contacts a triangle gets a grasp", "[grasp_tracker]") {
  Rig rig("tracking.grasp_tracker", kWiring, {{"facing_point_contacts", "true"}});
  rig.feed().object = triangle();
  rig.cycle();
  CHECK(status_word(rig) == "new");
  REQUIRE(rig.out<grasp::SelectedGrasp>("grasp"));
  CHECK(rig.out<grasp::SelectedGrasp>("grasp")->evaluation.failing == 1);  // the corner is not flat
}

TEST_CASE("the translation is chosen by parameter", "[grasp_tracker]") {
  // On the square the moments translation fails (a new search), the homography carries the grasp.
  Rig rig("tracking.grasp_tracker", kWiring, {{"translation", "homography"}});
  const vision::ObjectDescription sq = square();
  rig.feed().object = sq;
  rig.cycle();
  REQUIRE(status_word(rig) == "new");
  rig.cycle();
  CHECK(status_word(rig) == "tracked");
  Rig moments("tracking.grasp_tracker", kWiring, {{"translation", "moments"}});
  moments.feed().object = sq;
  moments.cycle();
  moments.cycle();
  CHECK(status_word(moments) == "new");
}

TEST_CASE("smoothing changes the grasp points only when it is on", "[grasp_tracker]") {
  Rig plain("tracking.grasp_tracker", kWiring), smoothed("tracking.grasp_tracker", kWiring, {{"smoothing", "exponential"}});
  for (Rig* rig : {&plain, &smoothed}) {
    rig->feed().object = plate(kStart, 0.0);
    rig->cycle();
    rig->feed().object = plate(kStart + cv::Point2d(20, 0), 0.0);
    rig->cycle();
  }
  const auto* a = plain.out<grasp::SelectedGrasp>("grasp");
  const auto* b = smoothed.out<grasp::SelectedGrasp>("grasp");
  REQUIRE(a);
  REQUIRE(b);
  // Weight 0.5: half way between the first grasp and the moved one.
  CHECK(b->point1.x == Approx(a->point1.x - 10.0).margin(1.0));
}

TEST_CASE("bad grasp tracker parameters are refused with the parameter's name", "[grasp_tracker]") {
  CHECK_THAT(refusal("tracking.grasp_tracker", "translation", "affine"), Catch::Contains("affine"));
  CHECK_THAT(refusal("tracking.grasp_tracker", "window_size", "0"), Catch::Contains("out of range"));
  CHECK_THAT(refusal("tracking.grasp_tracker", "evaluation_tolerance", "6"), Catch::Contains("out of range"));
  CHECK_THAT(refusal("tracking.grasp_tracker", "smoothing", "median"), Catch::Contains("median"));
  CHECK_THAT(refusal("tracking.grasp_tracker", "min_opening_px", "2000"), Catch::Contains("max_opening_px"));
  CHECK(refusal("tracking.grasp_tracker", "translation", "homography").empty());
  CHECK(refusal("tracking.grasp_tracker", "translation", "bspline").empty());
}
