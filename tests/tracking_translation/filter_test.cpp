// Smoothing and prediction of the grasp points (thesis §7.3 future work), off by default: their
// effect on the tracked points of a noisy sequence moving at constant velocity.
#include <cmath>
#include <cstdio>
#include <memory>
#include <vector>

#include <catch2/catch.hpp>

#include "agarre/tracking/grasp_tracker.hpp"
#include "agarre/tracking/moments_translator.hpp"
#include "scenes.hpp"

namespace agarre::tracking::test {

namespace {

struct FilterEffect {
  double rms_error_px = 0.0;       // of the output points against the truth
  double rms_jitter_px = 0.0;      // of their second difference p(t) - 2 p(t-1) + p(t-2) (~0 for the truth)
  double rms_prediction_px = 0.0;  // Kalman: of the previous step's prediction against the truth
};

// Along a sequence translating at 1.5 px and turning 0.5 deg per frame, with contour noise.
FilterEffect effect(PointFilterParams filter) {
  TrackerParams params;
  params.search = search_params();
  params.filter = filter;
  GraspTracker tracker(params, std::make_unique<MomentsTranslator>());
  const cv::Mat mask = plate_mask();
  const TrackingOutput& first = tracker.step(view(mask, similarity(0, 1.0, {}), 25.0, 500));
  REQUIRE(first.grasp);
  cv::Point2d g1 = first.grasp->point1(), g2 = first.grasp->point2();
  std::vector<std::pair<cv::Point2d, cv::Point2d>> outputs{{first.point1, first.point2}};
  // The previous step's prediction, when there is one (a plain pair: g++ 12 warns on an optional here).
  std::pair<cv::Point2d, cv::Point2d> prediction{};
  bool has_prediction = first.predicted.has_value();
  if (has_prediction) prediction = *first.predicted;
  double error = 0.0, jitter = 0.0, predicted = 0.0;
  int errors = 0, jitters = 0, predictions = 0;
  constexpr int frames = 40, settle = 5;
  const auto squared = [](cv::Point2d d) { return d.dot(d); };
  for (int i = 1; i < frames; ++i) {
    const cv::Matx33d truth = similarity(0.5 * i, 1.0, {1.5 * i - 30.0, 0.0});
    const TrackingOutput& out = tracker.step(view(mask, truth, 25.0, 500 + i));
    REQUIRE(out.grasp);
    if (out.status == TrackingStatus::new_grasp) {  // another grasp from here on: the filter restarts
      g1 = apply(truth.inv(), out.grasp->point1());
      g2 = apply(truth.inv(), out.grasp->point2());
      outputs.clear();
      has_prediction = false;
    }
    const cv::Point2d t1 = apply(truth, g1), t2 = apply(truth, g2);
    outputs.emplace_back(out.point1, out.point2);
    if (outputs.size() > static_cast<std::size_t>(settle)) {
      error += squared(out.point1 - t1) + squared(out.point2 - t2);
      errors += 2;
      const auto& a = outputs[outputs.size() - 3];
      const auto& b = outputs[outputs.size() - 2];
      jitter += squared(out.point1 - 2.0 * b.first + a.first) + squared(out.point2 - 2.0 * b.second + a.second);
      jitters += 2;
      if (has_prediction) {
        predicted += squared(prediction.first - t1) + squared(prediction.second - t2);
        predictions += 2;
      }
    }
    has_prediction = out.predicted.has_value();
    if (has_prediction) prediction = *out.predicted;
  }
  FilterEffect result;
  result.rms_error_px = std::sqrt(error / errors);
  result.rms_jitter_px = std::sqrt(jitter / jitters);
  if (predictions > 0) result.rms_prediction_px = std::sqrt(predicted / predictions);
  return result;
}

}  // namespace

TEST_CASE("filters: off by default, the output points are the grasp's own", "[filter]") {
  CHECK(TrackerParams{}.filter.mode == PointFilterMode::none);
  GraspPointFilter filter;
  const auto [a, b] = filter.update({1, 2}, {3, 4});
  CHECK(a == cv::Point2d(1, 2));
  CHECK(b == cv::Point2d(3, 4));
  CHECK_FALSE(filter.predicted());
}

TEST_CASE("filters: the Kalman filter follows a constant velocity exactly and predicts it", "[filter]") {
  PointFilterParams params;
  params.mode = PointFilterMode::kalman;
  GraspPointFilter filter(params);
  std::pair<cv::Point2d, cv::Point2d> out;
  for (int i = 0; i < 50; ++i) out = filter.update({2.0 * i, -1.0 * i}, {10.0, 3.0 * i});
  CHECK(cv::norm(out.first - cv::Point2d(98, -49)) < 0.05);
  const auto next = filter.predicted();
  REQUIRE(next);
  CHECK(cv::norm(next->second - cv::Point2d(10, 150)) < 0.1);
}

TEST_CASE("filters: effect on a noisy sequence", "[filter][sequence]") {
  const FilterEffect raw = effect({});
  PointFilterParams exponential;
  exponential.mode = PointFilterMode::exponential;
  PointFilterParams average;
  average.mode = PointFilterMode::moving_average;
  average.average_length = 3;
  PointFilterParams kalman;
  kalman.mode = PointFilterMode::kalman;
  kalman.kalman_acceleration_px = 0.3;
  const FilterEffect e = effect(exponential), m = effect(average), k = effect(kalman);
  std::printf("filters on a noisy moving sequence, RMS error / jitter: raw %.2f / %.2f px, exponential(0.5) %.2f / "
              "%.2f px, moving average(3) %.2f / %.2f px, Kalman %.2f / %.2f px, Kalman one-step prediction %.2f px\n",
              raw.rms_error_px, raw.rms_jitter_px, e.rms_error_px, e.rms_jitter_px, m.rms_error_px, m.rms_jitter_px,
              k.rms_error_px, k.rms_jitter_px, k.rms_prediction_px);
  // Smoothing removes jitter; the averaging filters lag behind the motion, the constant-velocity
  // model does not, and its one-step prediction is about as good as the measurement.
  CHECK(e.rms_jitter_px < 0.8 * raw.rms_jitter_px);
  CHECK(m.rms_jitter_px < 0.8 * raw.rms_jitter_px);
  CHECK(k.rms_jitter_px < 0.8 * raw.rms_jitter_px);
  CHECK(k.rms_error_px < raw.rms_error_px + 0.5);
  CHECK(k.rms_prediction_px < raw.rms_error_px + 1.5);
}

TEST_CASE("filter parameters out of range are refused naming the parameter", "[filter]") {
  PointFilterParams params;
  params.exponential_weight = 0.0;
  CHECK_THROWS_WITH(GraspPointFilter(params), Catch::Contains("exponential_weight"));
  params = {};
  params.average_length = 0;
  CHECK_THROWS_WITH(GraspPointFilter(params), Catch::Contains("average_length"));
}

}  // namespace agarre::tracking::test
