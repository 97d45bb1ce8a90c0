// One step of the grasp tracking filter (algorithm 5.2) on a ~500-point contour with each
// translation method, the translation alone, and the stereo translation (docs/tracking.md).
#include <memory>

#include <benchmark/benchmark.h>
#include <opencv2/imgproc.hpp>

#include "agarre/tracking/bspline_translator.hpp"
#include "agarre/tracking/grasp_tracker.hpp"
#include "agarre/tracking/homography_translator.hpp"
#include "agarre/tracking/moments_translator.hpp"
#include "agarre/tracking/stereo_translation.hpp"
#include "agarre/vision/object_extractor.hpp"

namespace {

using namespace agarre;

// A plate with a notch, about 500 contour points, turned by `angle_deg` and moved by `shift`.
vision::ObjectDescription plate(double angle_deg, cv::Point2d shift) {
  const std::vector<cv::Point2d> outline{{-80, -50}, {60, -50}, {80, -30}, {80, 50}, {10, 50},
                                         {10, 25},   {-10, 25}, {-10, 50}, {-80, 50}};
  const double a = angle_deg * CV_PI / 180.0;
  std::vector<cv::Point> polygon;
  for (const auto& p : outline)
    polygon.emplace_back(cv::Point2d(320 + shift.x + std::cos(a) * p.x - std::sin(a) * p.y,
                                     240 + shift.y + std::sin(a) * p.x + std::cos(a) * p.y));
  cv::Mat image = cv::Mat::zeros(480, 640, CV_8UC1);
  cv::fillPoly(image, std::vector<std::vector<cv::Point>>{polygon}, 255);
  vision::ObjectExtractor extractor;
  vision::ObjectList list;
  extractor.extract(image, list);
  return list.objects.at(0);
}

grasp::SearchParams search_params() {
  grasp::SearchParams params;
  params.evaluation.gripper.max_opening_px = 300.0;
  return params;
}

template <typename Translator>
void tracking_step(benchmark::State& state) {
  const vision::ObjectDescription first = plate(0.0, {}), next = plate(3.0, {2.0, 1.0});
  tracking::TrackerParams params;
  params.search = search_params();
  tracking::GraspTracker tracker(params, std::make_unique<Translator>());
  tracker.step(first);
  bool odd = true;
  for (auto _ : state) {
    // Alternate so that each step is a real translation between two different objects.
    benchmark::DoNotOptimize(tracker.step(odd ? next : first).status);
    odd = !odd;
  }
  state.counters["contour_points"] = first.external().point_count();
}

template <typename Translator>
void translation_only(benchmark::State& state) {
  const vision::ObjectDescription first = plate(0.0, {}), next = plate(3.0, {2.0, 1.0});
  grasp::GraspSearcher searcher(search_params());
  grasp::SearchResult result;
  searcher.search(first, result);
  Translator translator;
  for (auto _ : state) benchmark::DoNotOptimize(translator.translate(*result.best, next).status);
}

template <typename Translator>
void stereo_translation(benchmark::State& state) {
  // The right image of a plane parallel to the image planes: the same shape, shifted left by
  // the disparity.
  const vision::ObjectDescription left = plate(0.0, {}), right = plate(0.0, {-40.0, 0.0});
  vision::StereoHead head;
  head.left = head.right = vision::CameraIntrinsics::centred(0.004, 6e-6, 640, 480);
  head.baseline_m = 0.06;
  grasp::GraspSearcher searcher(search_params());
  grasp::SearchResult result;
  searcher.search(left, result);
  Translator translator;
  for (auto _ : state)
    benchmark::DoNotOptimize(
        tracking::translate_stereo(translator, head, vision::CameraSide::left, *result.best, right).point1.status);
}

}  // namespace

BENCHMARK(tracking_step<tracking::MomentsTranslator>)->Name("tracking_step/moments")->Unit(benchmark::kMicrosecond);
BENCHMARK(tracking_step<tracking::HomographyTranslator>)->Name("tracking_step/homography")->Unit(benchmark::kMicrosecond);
BENCHMARK(tracking_step<tracking::BSplineTranslator>)->Name("tracking_step/bspline")->Unit(benchmark::kMicrosecond);
BENCHMARK(translation_only<tracking::MomentsTranslator>)->Name("translate/moments")->Unit(benchmark::kMicrosecond);
BENCHMARK(translation_only<tracking::HomographyTranslator>)->Name("translate/homography")->Unit(benchmark::kMicrosecond);
BENCHMARK(translation_only<tracking::BSplineTranslator>)->Name("translate/bspline")->Unit(benchmark::kMicrosecond);
BENCHMARK(stereo_translation<tracking::MomentsTranslator>)->Name("stereo/moments")->Unit(benchmark::kMicrosecond);
BENCHMARK(stereo_translation<tracking::HomographyTranslator>)->Name("stereo/homography")->Unit(benchmark::kMicrosecond);
BENCHMARK(stereo_translation<tracking::BSplineTranslator>)->Name("stereo/bspline")->Unit(benchmark::kMicrosecond);
BENCHMARK_MAIN();
