// The finger pads' footprint (docs/grasp-search.md "Finger pads", SearchParams::check_finger_pads):
// on a shape whose best grasp puts a pad on a neighbouring leg, and on MPEG-7 silhouettes, every
// grasp kept as clear has pad rectangles that hold no pixel of the silhouette but at the contacts.
#include <algorithm>
#include <chrono>
#include <filesystem>
#include <vector>

#include <catch2/catch.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "agarre/grasp/finger_pads.hpp"
#include "agarre/grasp/grasp_search.hpp"
#include "agarre/vision/object_extractor.hpp"
#include "shapes.hpp"

using namespace agarre;
using namespace agarre::grasp;

namespace {

// The silhouette by OpenCV's contour drawing (the checker rasterises it its own way).
cv::Mat1b silhouette(const vision::ObjectDescription& object, cv::Size size) {
  cv::Mat1b mask = cv::Mat1b::zeros(size);
  for (std::size_t c = 0; c < object.contours.size(); ++c) {
    std::vector<std::vector<cv::Point>> polygon(1);
    for (const cv::Point2d& p : object.contours[c].points) polygon[0].emplace_back(cvRound(p.x), cvRound(p.y));
    cv::drawContours(mask, polygon, 0, cv::Scalar(c == 0 ? 255 : 0), cv::FILLED);
    cv::drawContours(mask, polygon, 0, cv::Scalar(255), 1);
  }
  return mask;
}

// Object pixels in the pad's rectangle drawn as a polygon, a pixel inside its border on each side
// (the two rasterisations may differ by one at the edges).
int pad_overlap(const cv::Mat1b& object, cv::Point2d contact, cv::Point2d other, const GripperModel& gripper) {
  cv::Point2d out = contact - other;
  out /= cv::norm(out);
  const cv::Point2d across(-out.y, out.x);
  const double near = kPadContactDepth_px + 1.0, far = gripper.pad_reach_px - 1.0;
  const double half = 0.5 * gripper.pad_width_px - 1.0;
  const std::vector<cv::Point> corners{contact + out * near - across * half, contact + out * far - across * half,
                                       contact + out * far + across * half, contact + out * near + across * half};
  cv::Mat1b pad = cv::Mat1b::zeros(object.size());
  cv::fillConvexPoly(pad, corners, cv::Scalar(255));
  return cv::countNonZero(pad & object);
}

int pads_overlap(const cv::Mat1b& object, const GraspCandidate& grasp, const GripperModel& gripper) {
  return pad_overlap(object, grasp.point1, grasp.point2, gripper) + pad_overlap(object, grasp.point2, grasp.point1, gripper);
}

// Two legs 30 px wide and 10 px apart under a bridge, the right one half as long: the centroid is
// in the long leg beside the short one, so the thesis's best grasp, across the long leg through
// the centroid, puts its inner pad on the short leg. Clear: across the long leg below the short.
cv::Mat1b legs() {
  cv::Mat1b image = test::blank();
  cv::rectangle(image, cv::Rect(100, 100, 30, 200), cv::Scalar(255), cv::FILLED);
  cv::rectangle(image, cv::Rect(140, 100, 30, 100), cv::Scalar(255), cv::FILLED);
  cv::rectangle(image, cv::Rect(100, 100, 70, 20), cv::Scalar(255), cv::FILLED);
  return image;
}

SearchParams pad_params(double max_opening_px, double pad_width_px, double pad_reach_px) {
  SearchParams params = test::params_for(max_opening_px);
  params.evaluation.gripper.pad_width_px = pad_width_px;
  params.evaluation.gripper.pad_reach_px = pad_reach_px;
  return params;
}

}  // namespace

TEST_CASE("the pad checker sees a limb in a pad's rectangle and nothing beside a flat side", "[search][pads]") {
  const auto object = test::describe(legs());
  PadChecker checker;
  checker.set_object(object);
  GripperModel gripper;
  gripper.pad_width_px = 20.0;
  gripper.pad_reach_px = 20.0;
  CHECK(checker.covers({115, 200}));
  CHECK_FALSE(checker.covers({135, 250}));
  CHECK(checker.covers({135, 110}));  // the bridge over the gap
  // Across the long leg beside the short one: the inner pad closes onto the short leg.
  CHECK_FALSE(checker.pad_clear({129, 170}, {100, 170}, gripper));
  CHECK(checker.pad_clear({100, 170}, {129, 170}, gripper));
  // Below the short leg both are clear; a pad narrower than the 10 px gap reaching into it too.
  CHECK(checker.pads_clear({100, 260}, {129, 260}, gripper));
  gripper.pad_width_px = 6.0;
  gripper.pad_reach_px = 9.0;
  CHECK(checker.pad_clear({129, 170}, {100, 170}, gripper));
}

TEST_CASE("with the pads checked the grasp moves off the neighbouring leg", "[search][pads]") {
  const cv::Mat1b image = legs();
  const auto object = test::describe(image);
  const cv::Mat1b mask = silhouette(object, image.size());
  SearchParams params = pad_params(60.0, 20.0, 20.0);
  SearchResult result;

  GraspSearcher thesis(params);
  REQUIRE(thesis.search(object, result) == SearchStatus::ok);
  const GraspCandidate blocked = result.candidates.front();
  CHECK(pads_overlap(mask, blocked, params.evaluation.gripper) > 50);
  CHECK_FALSE(blocked.pads_blocked);  // not looked at
  CHECK(result.note.empty());

  params.check_finger_pads = true;
  GraspSearcher searcher(params);
  REQUIRE(searcher.search(object, result) == SearchStatus::ok);
  const GraspCandidate& clear = result.candidates.front();
  CHECK_FALSE(clear.pads_blocked);
  CHECK(result.note.empty());
  CHECK(pads_overlap(mask, clear, params.evaluation.gripper) == 0);
  CHECK(clear.evaluation.feasible);
  CHECK(std::min(clear.point1.y, clear.point2.y) > 205.0);  // below the short leg, pad half-width included
}

TEST_CASE("when no grasp is clear the best is kept and the result says so", "[search][pads]") {
  // Pads wider than the long leg's free length below the short one, and reaching across the gap.
  const auto object = test::describe(legs());
  SearchParams params = pad_params(60.0, 250.0, 20.0);
  params.check_finger_pads = true;
  GraspSearcher searcher(params);
  SearchResult result;
  REQUIRE(searcher.search(object, result) == SearchStatus::ok);
  CHECK(result.candidates.front().pads_blocked);
  CHECK(result.candidates.front().evaluation.feasible);
  CHECK_THAT(result.note, Catch::Contains("finger pads"));
}

TEST_CASE("the pads' check needs a footprint", "[search][pads]") {
  SearchParams params = test::params_for(60.0);
  params.check_finger_pads = true;
  CHECK_THROWS_WITH(GraspSearcher(params), Catch::Contains("pad_width_px"));
  params = pad_params(60.0, 20.0, 20.0);
  params.check_finger_pads = true;
  GraspSearcher searcher(params);
  GripperModel none = params.evaluation.gripper;
  none.pad_reach_px = 0.0;
  CHECK_THROWS_WITH(searcher.set_gripper(none), Catch::Contains("pad_reach_px"));
  CHECK(searcher.params().evaluation.gripper.pad_reach_px == 20.0);
}

TEST_CASE("on MPEG-7 silhouettes a grasp kept as clear has no object pixel under its pads", "[search][pads][mpeg7]") {
  std::vector<std::filesystem::path> paths;
  for (const auto& entry : std::filesystem::directory_iterator(AGARRE_MPEG7_DIR))
    if (entry.path().extension() == ".png") paths.push_back(entry.path());
  std::sort(paths.begin(), paths.end());
  REQUIRE(paths.size() >= 100);
  vision::ObjectExtractor extractor;
  vision::ObjectList objects;
  int searched = 0, clear = 0, moved = 0;
  std::chrono::duration<double> thesis_s{0}, pads_s{0};
  for (std::size_t i = 0; i < paths.size(); i += 7) {
    const cv::Mat binary = cv::imread(paths[i].string(), cv::IMREAD_GRAYSCALE);
    REQUIRE(!binary.empty());
    REQUIRE(extractor.extract(binary > 0, objects).ok);
    const vision::ObjectDescription& object = *std::max_element(
        objects.objects.begin(), objects.objects.end(),
        [](const auto& a, const auto& b) { return a.moments.area_px2 < b.moments.area_px2; });
    // The campaign's proportions: a 10 cm object, 2 cm pads reaching 1.7 cm, a 9 cm opening.
    const double side = std::max(object.bounding_box.width, object.bounding_box.height);
    SearchParams params = pad_params(0.9 * side, 0.2 * side, 0.17 * side);
    SearchResult result;
    GraspSearcher thesis(params);
    auto start = std::chrono::steady_clock::now();
    const SearchStatus thesis_status = thesis.search(object, result);
    thesis_s += std::chrono::steady_clock::now() - start;
    const cv::Mat1b mask = silhouette(object, binary.size());
    const bool thesis_clear =
        thesis_status == SearchStatus::ok && pads_overlap(mask, result.candidates.front(), params.evaluation.gripper) == 0;

    params.check_finger_pads = true;
    GraspSearcher searcher(params);
    start = std::chrono::steady_clock::now();
    const SearchStatus status = searcher.search(object, result);
    pads_s += std::chrono::steady_clock::now() - start;
    REQUIRE(status == thesis_status);  // the pads reorder the grasps, they remove none
    if (status != SearchStatus::ok) continue;
    ++searched;
    const GraspCandidate& top = result.candidates.front();
    INFO(paths[i].filename().string());
    CHECK(top.pads_blocked == !result.note.empty());
    if (top.pads_blocked) continue;
    ++clear;
    CHECK(pads_overlap(mask, top, params.evaluation.gripper) == 0);
    moved += !thesis_clear;
  }
  WARN(searched << " searched, " << clear << " clear, " << moved << " moved off the object; search "
                << thesis_s.count() << " s, with the pads " << pads_s.count() << " s");
  CHECK(searched >= 90);
  CHECK(moved > 0);
  CHECK(clear >= searched * 3 / 4);
}

