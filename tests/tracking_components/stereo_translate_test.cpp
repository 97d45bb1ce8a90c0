// tracking.stereo_translate (thesis §5.3, table 5.13): a plate seen by the simulated head, its
// right view the left one shifted by the disparity f b / Z; the translated grasp points and the
// reconstructed depth agree with that ground truth, for either translation and reference side.
#include <catch2/catch.hpp>

#include <string>
#include <vector>

#include "agarre/grasp/grasp_search.hpp"
#include "agarre/grasp/search_summary.hpp"
#include "agarre/vision/simulated_stereo_head.hpp"
#include "agarre/types/basic.hpp"
#include "tracking_fixture.hpp"

namespace {
using namespace agarre;
using namespace agarre::tracking::test;

const Wiring kWiring = {{"grasp", "grasp"}, {"object", "reference_object"}, {"other_object", "object"}};
constexpr double kDisparityPx = 40.0;  // an integer shift: the right plate is exactly the left one moved

grasp::SelectedGrasp search(const vision::ObjectDescription& object) {
  grasp::GraspSearcher searcher(grasp::SearchParams{});
  grasp::SearchResult result;
  REQUIRE(searcher.search(object, result) == grasp::SearchStatus::ok);
  grasp::SelectedGrasp g;
  grasp::summarize(*result.best, result.candidates.front().evaluation, g);
  return g;
}

}  // namespace

TEST_CASE("the left grasp is translated to the right image and reconstructed at the true depth", "[stereo]") {
  const vision::StereoHead head = vision::simulated_stereo_head();
  const double true_depth_m = head.left.fx_px() * head.baseline_m / kDisparityPx;  // Z = f b / d
  const cv::Point2d left_centre(360, 240), right_centre = left_centre - cv::Point2d(kDisparityPx, 0);
  const vision::ObjectDescription left = plate(left_centre, 20.0), right = plate(right_centre, 20.0);
  const grasp::SelectedGrasp left_grasp = search(left);

  for (const char* translation : {"moments", "homography", "bspline"}) {
    INFO(translation);
    Rig rig("tracking.stereo_translate", kWiring, {{"translation", translation}});
    rig.feed().object = left;
    rig.feed().other_object = right;
    rig.feed().grasp = left_grasp;
    rig.cycle();
    const grasp::SelectedGrasp* g = rig.out<grasp::SelectedGrasp>("grasp");
    REQUIRE(g);
    CHECK(cv::norm(g->point1 - (left_grasp.point1 - cv::Point2d(kDisparityPx, 0))) < 1.5);
    CHECK(cv::norm(g->point2 - (left_grasp.point2 - cv::Point2d(kDisparityPx, 0))) < 1.5);
    const std::vector<double>* xyz = rig.out<std::vector<double>>("points");
    REQUIRE(xyz);
    REQUIRE(xyz->size() == 6);
    CHECK((*xyz)[2] == Approx(true_depth_m).epsilon(0.04));
    CHECK((*xyz)[5] == Approx(true_depth_m).epsilon(0.04));
    REQUIRE(rig.out<double>("depth_m"));
    CHECK(*rig.out<double>("depth_m") == Approx(0.5 * ((*xyz)[2] + (*xyz)[5])));
    REQUIRE(rig.out<std::string>("status"));
    CHECK_THAT(*rig.out<std::string>("status"), Catch::StartsWith("ok: translated by"));
  }
}

TEST_CASE("with the right image as reference the grasp goes to the left one", "[stereo]") {
  const cv::Point2d left_centre(360, 240), right_centre = left_centre - cv::Point2d(kDisparityPx, 0);
  const vision::ObjectDescription left = plate(left_centre, -10.0), right = plate(right_centre, -10.0);
  const grasp::SelectedGrasp right_grasp = search(right);
  Rig rig("tracking.stereo_translate", kWiring, {{"reference_side", "right"}});
  rig.feed().object = right;
  rig.feed().other_object = left;
  rig.feed().grasp = right_grasp;
  rig.cycle();
  const grasp::SelectedGrasp* g = rig.out<grasp::SelectedGrasp>("grasp");
  REQUIRE(g);
  CHECK(cv::norm(g->point1 - (right_grasp.point1 + cv::Point2d(kDisparityPx, 0))) < 1.5);
  REQUIRE(rig.out<std::vector<double>>("points"));  // positive disparity: reconstructed
}

TEST_CASE("a missing input gives no outputs, swapped images give no 3D points", "[stereo]") {
  const vision::ObjectDescription left = plate({360, 240}, 0.0), right = plate({320, 240}, 0.0);
  const grasp::SelectedGrasp left_grasp = search(left);
  Rig rig("tracking.stereo_translate", kWiring);
  rig.feed().object = left;
  rig.feed().grasp = left_grasp;  // no other object
  rig.cycle();
  CHECK_FALSE(rig.out<grasp::SelectedGrasp>("grasp"));
  CHECK_FALSE(rig.out<std::vector<double>>("points"));
  CHECK_FALSE(rig.out<std::string>("status"));
  // The right object given as the left one's: a negative disparity, refused rather than mirrored.
  rig.feed().object = right;
  rig.feed().other_object = left;
  rig.feed().grasp = search(right);
  rig.cycle();
  REQUIRE(rig.out<grasp::SelectedGrasp>("grasp"));
  CHECK_FALSE(rig.out<std::vector<double>>("points"));
  CHECK_FALSE(rig.out<double>("depth_m"));
  REQUIRE(rig.out<std::string>("status"));
  CHECK_THAT(*rig.out<std::string>("status"), Catch::Contains("no 3D points"));
}

TEST_CASE("bad stereo translation parameters are refused with the parameter's name", "[stereo]") {
  CHECK_THAT(refusal("tracking.stereo_translate", "calibration", "/nonexistent/head.xml"),
             Catch::Contains("calibration") && Catch::Contains("/nonexistent/head.xml"));
  CHECK_THAT(refusal("tracking.stereo_translate", "reference_side", "middle"), Catch::Contains("middle"));
  CHECK_THAT(refusal("tracking.stereo_translate", "translation", "affine"), Catch::Contains("affine"));
  CHECK(refusal("tracking.stereo_translate", "translation", "bspline").empty());
  const std::string sim = agarre::test::source_dir() + "/plugins/vision/camera/data/sim_stereo_head.xml";
  CHECK(refusal("tracking.stereo_translate", "calibration", sim).empty());
}
