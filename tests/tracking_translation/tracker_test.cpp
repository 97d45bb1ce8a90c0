// The grasp search and tracking filter (thesis §5.4, algorithm 5.2), branch by branch, and a
// long noisy sequence along which the grasp survives.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <memory>
#include <set>

#include <catch2/catch.hpp>
#include <opencv2/imgproc.hpp>

#include "agarre/tracking/bspline_translator.hpp"
#include "agarre/tracking/grasp_tracker.hpp"
#include "agarre/tracking/homography_translator.hpp"
#include "agarre/tracking/moments_translator.hpp"
#include "scenes.hpp"

namespace agarre::tracking::test {

namespace {

// The moments translation, refusing the grasps computed on chosen objects (named by the left
// edge of their bounding box): drives the branches of algorithm 5.2 deterministically.
class RefusingTranslator final : public GraspTranslator {
 public:
  std::set<int> refused_left_edges;
  bool refuse_all = false;
  std::string_view name() const override { return "refusing"; }
  TranslationResult translate(const grasp::GraspDescription& grasp, const vision::ObjectDescription& object) override {
    if (refuse_all || refused_left_edges.count(grasp.object().bounding_box.x) != 0) {
      TranslationResult refused;
      refused.status = TranslationStatus::off_contour;
      refused.reason = "refused by the test";
      return refused;
    }
    return moments_.translate(grasp, object);
  }

 private:
  MomentsTranslator moments_;
};

TrackerParams tracker_params() {
  TrackerParams params;
  params.search = search_params();
  return params;
}

vision::ObjectDescription plate_at(double angle_deg, cv::Point2d shift, double noise = 0.0, int seed = 1) {
  return view(plate_mask(), similarity(angle_deg, 1.0, shift), noise, seed);
}

vision::ObjectDescription triangle() {
  cv::Mat image = cv::Mat::zeros(480, 640, CV_8UC1);
  cv::fillPoly(image, std::vector<std::vector<cv::Point>>{{{320, 150}, {420, 320}, {220, 320}}}, 255);
  return describe(image);
}

}  // namespace

TEST_CASE("algorithm 5.2: search on the first object, then track", "[tracker]") {
  GraspTracker tracker(tracker_params(), std::make_unique<MomentsTranslator>());
  const TrackingOutput& first = tracker.step(plate_at(0, {}));
  REQUIRE(first.status == TrackingStatus::new_grasp);
  CHECK(first.searched);
  REQUIRE(first.grasp);
  const auto truth = std::pair{apply(similarity(4, 1.0, {3, -2}), first.grasp->point1()),
                               apply(similarity(4, 1.0, {3, -2}), first.grasp->point2())};
  const TrackingOutput& second = tracker.step(plate_at(4, {3, -2}));
  CHECK(second.status == TrackingStatus::tracked);
  CHECK_FALSE(second.searched);
  CHECK(second.translations == 1);
  REQUIRE(second.evaluation);
  CHECK(second.evaluation->failing <= 1);
  CHECK(point_error({second.point1, second.point2}, truth) < 3.0);
  CHECK(tracker.window().size() == 2);
}

TEST_CASE("algorithm 5.2: the last grasp fails, an earlier one of the window is recovered", "[tracker]") {
  auto owned = std::make_unique<RefusingTranslator>();
  RefusingTranslator& translator = *owned;
  GraspTracker tracker(tracker_params(), std::move(owned));
  REQUIRE(tracker.step(plate_at(0, {})).status == TrackingStatus::new_grasp);
  const vision::ObjectDescription second = plate_at(2, {6, 0});
  REQUIRE(tracker.step(second).status == TrackingStatus::tracked);
  translator.refused_left_edges.insert(second.bounding_box.x);
  const TrackingOutput& third = tracker.step(plate_at(3, {9, 0}));
  CHECK(third.status == TrackingStatus::recovered_from_window);
  CHECK(third.translations == 2);
  CHECK_FALSE(third.searched);
  CHECK(tracker.window().size() == 3);  // the recovered grasp is copied at the end
}

TEST_CASE("algorithm 5.2: nothing in the window passes, a new grasp is searched for", "[tracker]") {
  auto owned = std::make_unique<RefusingTranslator>();
  RefusingTranslator& translator = *owned;
  TrackerParams params = tracker_params();
  params.window_size = 3;
  GraspTracker tracker(params, std::move(owned));
  tracker.step(plate_at(0, {}));
  tracker.step(plate_at(1, {2, 0}));
  tracker.step(plate_at(2, {4, 0}));
  tracker.step(plate_at(3, {6, 0}));
  CHECK(tracker.window().size() == 3);  // bounded by window_size
  translator.refuse_all = true;
  const TrackingOutput& out = tracker.step(plate_at(4, {8, 0}));
  CHECK(out.status == TrackingStatus::new_grasp);
  CHECK(out.translations == 3);
  CHECK(out.searched);
  CHECK(tracker.window().size() == 1);
}

TEST_CASE("algorithm 5.2: nothing passes and the search fails, the last grasp is kept as unstable", "[tracker]") {
  TrackerParams params = tracker_params();
  params.evaluation_tolerance = 0;
  GraspTracker tracker(params, std::make_unique<MomentsTranslator>());
  REQUIRE(tracker.step(plate_at(0, {})).status == TrackingStatus::new_grasp);
  const TrackingOutput& out = tracker.step(triangle());
  CHECK(out.status == TrackingStatus::unstable);
  CHECK(out.searched);
  REQUIRE(out.grasp);
  CHECK_THAT(out.reason, Catch::Contains("unstable"));
  CHECK(tracker.window().size() == 1);  // an unstable grasp is not added to the window
  // Nothing tracked and nothing found on the first object: none.
  GraspTracker fresh(params, std::make_unique<MomentsTranslator>());
  const TrackingOutput& none = fresh.step(triangle());
  CHECK(none.status == TrackingStatus::none);
  CHECK_FALSE(none.grasp);
}

TEST_CASE("tracker parameters out of range are refused naming the parameter", "[tracker]") {
  TrackerParams params = tracker_params();
  params.window_size = 0;
  CHECK_THROWS_WITH(GraspTracker(params, std::make_unique<MomentsTranslator>()), Catch::Contains("window_size"));
  params = tracker_params();
  params.evaluation_tolerance = 7;
  CHECK_THROWS_WITH(GraspTracker(params, std::make_unique<MomentsTranslator>()),
                    Catch::Contains("evaluation_tolerance"));
  CHECK_THROWS_WITH(GraspTracker(tracker_params(), nullptr), Catch::Contains("translator"));
}

TEST_CASE("a long noisy sequence: the grasp survives with each translation", "[tracker][sequence]") {
  enum Method { moments, homography, bspline };
  for (const Method method : {moments, homography, bspline}) {
    std::unique_ptr<GraspTranslator> translator;
    if (method == moments) translator = std::make_unique<MomentsTranslator>();
    else if (method == homography) translator = std::make_unique<HomographyTranslator>();
    else translator = std::make_unique<BSplineTranslator>();
    const std::string name(translator->name());
    GraspTracker tracker(tracker_params(), std::move(translator));
    const TrackingOutput& first = tracker.step(plate_at(0, {}, 25.0, 100));
    REQUIRE(first.status == TrackingStatus::new_grasp);
    const cv::Point2d g1 = first.grasp->point1(), g2 = first.grasp->point2();
    int kept = 0, searched = 0;
    double worst = 0.0;
    constexpr int frames = 60;
    for (int i = 1; i < frames; ++i) {
      const double angle = 40.0 * std::sin(i * 0.1);
      const cv::Point2d shift(60.0 * std::sin(i * 0.07), 30.0 * std::cos(i * 0.05) - 30.0);
      const TrackingOutput& out = tracker.step(plate_at(angle, shift, 25.0, 100 + i));
      INFO(name << ", frame " << i << ": " << to_string(out.status) << ", " << out.reason);
      REQUIRE(out.grasp);
      if (out.status == TrackingStatus::tracked || out.status == TrackingStatus::recovered_from_window) ++kept;
      if (out.status == TrackingStatus::new_grasp) ++searched;
      if (searched == 0) {
        const cv::Matx33d truth = similarity(angle, 1.0, shift);
        worst = std::max(worst, point_error({out.grasp->point1(), out.grasp->point2()},
                                            {apply(truth, g1), apply(truth, g2)}));
      }
    }
    std::printf("sequence of %d noisy frames, %s: %d kept (tracked or recovered), %d re-searched, worst error "
                "while the first grasp lasted %.2f px\n",
                frames, name.c_str(), kept, searched, worst);
    CHECK(kept >= frames - 4);
    // Consecutive homographies accumulate the error of each (thesis tables 5.11, 5.12); so do
    // consecutive spline registrations, less.
    CHECK(worst < (method == homography ? 16.0 : method == bspline ? 10.0 : 4.0));
  }
}

// A bar 200 x 60 px, grasped across through its centroid; `hooked`: a hook over the middle of its
// top edge, 10 px above it, where the top finger's pad would come down.
vision::ObjectDescription bar(bool hooked) {
  cv::Mat image = cv::Mat::zeros(480, 640, CV_8UC1);
  cv::rectangle(image, cv::Rect(220, 210, 200, 60), 255, cv::FILLED);
  if (hooked) {
    cv::rectangle(image, cv::Rect(300, 190, 45, 10), 255, cv::FILLED);
    cv::rectangle(image, cv::Rect(340, 190, 5, 20), 255, cv::FILLED);
  }
  return describe(image);
}

TEST_CASE("with the pads checked, a translated grasp whose pad meets the object is searched again", "[tracker][pads]") {
  TrackerParams params = tracker_params();
  params.search.check_finger_pads = true;
  params.search.evaluation.gripper.pad_width_px = 20.0;
  params.search.evaluation.gripper.pad_reach_px = 25.0;
  const vision::ObjectDescription hooked = bar(true);
  grasp::PadChecker pads;
  pads.set_object(hooked);

  GraspTracker tracker(params, std::make_unique<MomentsTranslator>());
  const TrackingOutput& first = tracker.step(bar(false));
  REQUIRE(first.status == TrackingStatus::new_grasp);
  REQUIRE(first.grasp);
  CHECK(std::abs(first.grasp->point1().x - first.grasp->point2().x) < 3.0);  // across the bar
  CHECK_FALSE(pads.pads_clear(first.grasp->point1(), first.grasp->point2(), params.search.evaluation.gripper));
  const TrackingOutput& second = tracker.step(hooked);
  CHECK(second.status == TrackingStatus::new_grasp);
  REQUIRE(second.grasp);
  CHECK(pads.pads_clear(second.grasp->point1(), second.grasp->point2(), params.search.evaluation.gripper));

  // Without the check the translated grasp is tracked, its pad on the hook.
  params.search.check_finger_pads = false;
  GraspTracker thesis(params, std::make_unique<MomentsTranslator>());
  thesis.step(bar(false));
  CHECK(thesis.step(hooked).status == TrackingStatus::tracked);
}

TEST_CASE("with the pads checked, the tracker starts from the first candidate within its tolerance",
          "[tracker][pads]") {
  // The hooked bar on a foot, with an opening of at most 60 px: every feasible grasp with both
  // pads clear (across the bar beside the hook and the foot, 59 px) fails one test, and the
  // clear ones rank first whatever they fail; the hook's own grasp (10 px) passes all five
  // tests, its pads on the bar.
  cv::Mat image = cv::Mat::zeros(480, 640, CV_8UC1);
  cv::rectangle(image, cv::Rect(220, 210, 200, 60), 255, cv::FILLED);
  cv::rectangle(image, cv::Rect(300, 190, 45, 10), 255, cv::FILLED);
  cv::rectangle(image, cv::Rect(340, 190, 5, 20), 255, cv::FILLED);
  cv::rectangle(image, cv::Rect(300, 270, 45, 20), 255, cv::FILLED);
  const vision::ObjectDescription object = describe(image);
  TrackerParams params = tracker_params();
  params.evaluation_tolerance = 0;
  params.search.check_finger_pads = true;
  params.search.evaluation.gripper.pad_width_px = 20.0;
  params.search.evaluation.gripper.pad_reach_px = 25.0;
  params.search.evaluation.gripper.max_opening_px = 60.0;

  grasp::GraspSearcher searcher(params.search);
  grasp::SearchResult search;
  REQUIRE(searcher.search(object, search) == grasp::SearchStatus::ok);
  REQUIRE_FALSE(search.candidates.front().pads_blocked);
  REQUIRE(search.candidates.front().evaluation.failing > params.evaluation_tolerance);
  const auto within = std::find_if(search.candidates.begin(), search.candidates.end(), [&](const grasp::GraspCandidate& c) {
    return c.evaluation.feasible && c.evaluation.failing <= params.evaluation_tolerance;
  });
  REQUIRE(within != search.candidates.end());

  // The first candidate alone would be refused on every cycle; the first within the tolerance
  // is tracked, and the reason says its pads may meet the object.
  GraspTracker tracker(params, std::make_unique<MomentsTranslator>());
  const TrackingOutput& out = tracker.step(object);
  INFO(out.reason);
  REQUIRE(out.status == TrackingStatus::new_grasp);
  REQUIRE(out.grasp);
  REQUIRE(out.evaluation);
  CHECK(out.evaluation->failing <= params.evaluation_tolerance);
  CHECK(cv::norm(out.grasp->point1() - within->point1) < 1e-9);
  CHECK(cv::norm(out.grasp->point2() - within->point2) < 1e-9);
  CHECK(out.reason.find("finger pads clear") != std::string::npos);
}

}  // namespace agarre::tracking::test
