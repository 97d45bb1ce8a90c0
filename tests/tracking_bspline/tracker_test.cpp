// The B-spline tracker (§5.3.1) on synthetic sequences: a shape moved by known similarities,
// with image noise; the pose error of the tracked spline and of the translated grasp points.
#include <catch2/catch.hpp>
#include <cmath>
#include <opencv2/imgproc.hpp>

#include "agarre/tracking/bspline_rrp.hpp"
#include "agarre/tracking/bspline_setup.hpp"
#include "agarre/tracking/bspline_tracker.hpp"
#include "shapes.hpp"

namespace agarre::tracking {

namespace {

const cv::Size image_size{640, 480};

double distance(cv::Point2d a, cv::Point2d b) { return std::hypot(a.x - b.x, a.y - b.y); }

ClosedBSpline moved(ClosedBSpline spline, const Similarity& motion) {
  spline.transform(motion.linear(), motion.translation);
  return spline;
}

struct SequenceResult {
  double max_pose_error_px = 0.0;   // tracked samples against the truly moved set-up spline
  double max_grasp_error_px = 0.0;  // translated grasp points against the truly moved ones
  int failures = 0;
};

// The shape drawn at its true pose in every frame, tracked from the spline set up on frame 0.
SequenceResult run_sequence(const ClosedBSpline& shape, const Similarity& per_frame, int frames, int object,
                            int background, double noise_sigma, BSplineTrackerParams params = {}) {
  const SetupResult setup = set_up_bspline(test::describe(test::render(shape, image_size, 255, 0)).external());
  REQUIRE(setup.ok);
  const SplineSampling sampling{100, 4};
  const vision::Contour sampled = sampled_contour(setup.spline, sampling);
  const cv::Point2d grasp1 = sampled.points[30], grasp2 = sampled.points[230];

  BSplineTracker tracker(params);
  tracker.reset(setup.spline);
  Similarity truth;
  SequenceResult result;
  for (int frame = 1; frame <= frames; ++frame) {
    // The motion of each frame is about the object's current centre.
    const cv::Point2d centre = truth.apply({320, 240});
    const Similarity step = Similarity::about(centre, per_frame.scale, per_frame.angle_rad, per_frame.translation);
    truth = step.after(truth);
    const cv::Mat image =
        test::render(moved(shape, truth), image_size, object, background, noise_sigma, static_cast<unsigned>(frame));
    const TrackResult tracked = tracker.track(image);
    if (!tracked.ok) {
      ++result.failures;
      continue;
    }
    const ClosedBSpline expected = moved(setup.spline, truth);
    result.max_pose_error_px =
        std::max(result.max_pose_error_px, test::max_sample_distance(tracker.spline(), expected));
    const auto points = translate_points(setup.spline, tracker.spline(), sampling, grasp1, grasp2);
    REQUIRE(points);
    result.max_grasp_error_px = std::max({result.max_grasp_error_px, distance(points->first, truth.apply(grasp1)),
                                          distance(points->second, truth.apply(grasp2))});
  }
  return result;
}

}  // namespace

TEST_CASE("the tracker follows a shape translated, rotated and scaled, with noise", "[tracker]") {
  const ClosedBSpline shape = test::lobed_spline({320, 240}, 80, 3, 0.3, 12);
  const Similarity per_frame{1.01, 0.03, {3.0, -2.0}};
  for (double noise_sigma : {0.0, 8.0, 20.0}) {
    INFO("noise " << noise_sigma << " grey levels");
    const SequenceResult r = run_sequence(shape, per_frame, 15, 190, 60, noise_sigma);
    CHECK(r.failures == 0);
    CHECK(r.max_pose_error_px < 1.0);
    CHECK(r.max_grasp_error_px < 1.0);
  }
}

TEST_CASE("the tracker follows a dark object on a light background", "[tracker]") {
  const ClosedBSpline shape = test::l_spline({320, 240}, 90);
  const SequenceResult r = run_sequence(shape, {0.99, -0.04, {-4.0, 2.5}}, 12, 40, 210, 10.0);
  CHECK(r.failures == 0);
  CHECK(r.max_pose_error_px < 1.0);
  CHECK(r.max_grasp_error_px < 1.0);
}

TEST_CASE("the tracker learns the edge polarity, or keeps the one it is given", "[tracker]") {
  const ClosedBSpline shape = test::lobed_spline({320, 240}, 80, 3, 0.3, 12);
  const SetupResult setup = set_up_bspline(test::describe(test::render(shape, image_size, 255, 0)).external());
  REQUIRE(setup.ok);
  BSplineTracker tracker;
  tracker.reset(setup.spline);
  CHECK(tracker.edge_sign() == 0);
  REQUIRE(tracker.track(test::render(shape, image_size, 200, 50)).ok);
  CHECK(tracker.edge_sign() == 1);  // grey rises going into the light object

  // Told the wrong polarity, the tracker finds no edge of that sign and fails.
  BSplineTrackerParams wrong;
  wrong.polarity = EdgePolarity::light_to_dark;
  BSplineTracker misled(wrong);
  misled.reset(setup.spline);
  CHECK(!misled.track(test::render(shape, image_size, 200, 50)).ok);
}

TEST_CASE("the tracker ignores a distractor edge within its search length", "[tracker]") {
  const ClosedBSpline shape = test::lobed_spline({320, 240}, 80, 3, 0.3, 12);
  const SetupResult setup = set_up_bspline(test::describe(test::render(shape, image_size, 255, 0)).external());
  REQUIRE(setup.ok);
  const Similarity motion = Similarity::about({320, 240}, 1.02, 0.05, {4.0, 3.0});
  cv::Mat image = test::render(moved(shape, motion), image_size, 190, 60, 6.0);
  // A bar of the same grey level crossing one lobe's edge region.
  cv::rectangle(image, cv::Rect(395, 150, 8, 180), cv::Scalar(190), cv::FILLED);
  BSplineTracker tracker;
  tracker.reset(setup.spline);
  const TrackResult r = tracker.track(image);
  REQUIRE(r.ok);
  CHECK(r.inliers < r.measured);  // the bar's edges were measured and rejected
  CHECK(test::max_sample_distance(tracker.spline(), moved(setup.spline, motion)) < 1.5);
}

TEST_CASE("the tracker reports what is wrong and leaves the spline in place", "[tracker]") {
  const ClosedBSpline shape = test::lobed_spline({320, 240}, 80, 3, 0.3, 12);
  BSplineTracker tracker;
  TrackResult r = tracker.track(test::render(shape, image_size, 200, 50));
  CHECK(!r.ok);
  CHECK_THAT(r.reason, Catch::Contains("call reset()"));

  tracker.reset(shape);
  r = tracker.track(cv::Mat(image_size, CV_8UC3, cv::Scalar(0, 0, 0)));
  CHECK(!r.ok);
  CHECK_THAT(r.reason, Catch::Contains("CV_8UC1"));

  r = tracker.track(cv::Mat(image_size, CV_8UC1, cv::Scalar(90)));  // the object is gone
  CHECK(!r.ok);
  CHECK_THAT(r.reason, Catch::Contains("too few edges"));
  CHECK(test::max_control_distance(tracker.spline(), shape) == 0.0);

  BSplineTrackerParams bad;
  bad.search_length_px = 0.0;
  CHECK_THROWS_WITH(BSplineTracker(bad), Catch::Contains("search_length_px must be in [1, 200] px"));
}

}  // namespace agarre::tracking
