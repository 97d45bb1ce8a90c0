// B-spline set-up (thesis §4.4.2) and one tracker step (§5.3.1) on a ~500-point contour: a
// three-lobed shape drawn from a reference spline, extracted by the perception library, and
// a noisy grey image of it moved by a small similarity. One core; the target for the
// tracker step is under 1 ms. Results in docs/bspline.md.

#include <benchmark/benchmark.h>

#include <cmath>
#include <numbers>
#include <opencv2/core.hpp>
#include <opencv2/imgproc.hpp>

#include "agarre/tracking/bspline_setup.hpp"
#include "agarre/tracking/bspline_tracker.hpp"
#include "agarre/vision/object_extractor.hpp"

namespace {

using namespace agarre;

tracking::ClosedBSpline lobed_spline(cv::Point2d centre, double radius) {
  std::vector<cv::Point2d> controls;
  for (int i = 0; i < 12; ++i) {
    const double angle = 2.0 * std::numbers::pi * i / 12;
    const double r = radius * (1.0 + 0.3 * std::cos(3.0 * angle));
    controls.push_back(centre + r * cv::Point2d(std::cos(angle), std::sin(angle)));
  }
  return tracking::ClosedBSpline(controls);
}

cv::Mat render(const tracking::ClosedBSpline& spline, uchar object, uchar background, double noise_sigma) {
  std::vector<cv::Point2d> samples;
  spline.sample(2000, samples);
  std::vector<cv::Point> polygon;
  for (const cv::Point2d& p : samples) polygon.emplace_back(cvRound(p.x * 16), cvRound(p.y * 16));
  cv::Mat image(320, 320, CV_8UC1, cv::Scalar(background));
  cv::fillPoly(image, std::vector<std::vector<cv::Point>>{polygon}, object, cv::LINE_AA, 4);
  if (noise_sigma > 0.0) {
    cv::Mat noise(image.size(), CV_16SC1);
    cv::randn(noise, 0, noise_sigma);
    cv::Mat noisy;
    image.convertTo(noisy, CV_16SC1);
    noisy += noise;
    noisy.convertTo(image, CV_8UC1);
  }
  return image;
}

const vision::Contour& contour() {
  static const vision::Contour external = [] {
    vision::ObjectExtractor extractor;
    vision::ObjectList objects;
    extractor.extract(render(lobed_spline({160, 160}, 78), 255, 0, 0.0), objects);
    return objects.objects.at(0).external();
  }();
  return external;
}

void BM_BSplineSetUp(benchmark::State& state) {
  cv::setNumThreads(1);
  tracking::SetupParams params;
  params.accuracy_px = static_cast<double>(state.range(0));
  tracking::SetupResult result;
  for (auto _ : state) {
    result = tracking::set_up_bspline(contour(), params);
    benchmark::DoNotOptimize(result.spline.control_points().data());
  }
  state.counters["contour_points"] = contour().point_count();
  state.counters["control_points"] = result.spline.control_point_count();
  state.counters["iterations"] = result.iterations;
  state.counters["achieved_px"] = result.accuracy_px;
}
BENCHMARK(BM_BSplineSetUp)
    ->Arg(1)
    ->Arg(2)
    ->Arg(3)
    ->Unit(benchmark::kMillisecond)
    ->Repetitions(5)
    ->ReportAggregatesOnly(true);

void BM_BSplineTrackerStep(benchmark::State& state) {
  cv::setNumThreads(1);
  const tracking::SetupResult setup = tracking::set_up_bspline(contour());
  if (!setup.ok) {
    state.SkipWithError(setup.reason.c_str());
    return;
  }
  tracking::ClosedBSpline moved = lobed_spline({160, 160}, 78);
  const tracking::Similarity motion = tracking::Similarity::about({160, 160}, 1.03, 0.04, {4.0, -3.0});
  moved.transform(motion.linear(), motion.translation);
  const cv::Mat next = render(moved, 200, 60, 8.0);
  tracking::BSplineTracker tracker;
  tracking::TrackResult result;
  for (auto _ : state) {
    tracker.reset(setup.spline);
    result = tracker.track(next);
    if (!result.ok) {
      state.SkipWithError(result.reason.c_str());
      break;
    }
  }
  state.counters["samples"] = tracker.params().samples;
  state.counters["control_points"] = setup.spline.control_point_count();
  state.counters["iterations"] = result.iterations;
  state.counters["inliers"] = result.inliers;
}
BENCHMARK(BM_BSplineTrackerStep)->Unit(benchmark::kMicrosecond)->Repetitions(9)->ReportAggregatesOnly(true);

}  // namespace

BENCHMARK_MAIN();
