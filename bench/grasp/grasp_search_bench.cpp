// Grasp search (thesis §5.2.7, issue 4) on one object whose external contour has about 1000
// points, with two holes, against the brute-force reference (every pair of points of all its
// contours). One core (cv::setNumThreads(1)); the target is under 1 ms median for the
// search. Results in docs/benchmarks.md and docs/grasp-search.md.

#include <benchmark/benchmark.h>
#include <opencv2/core.hpp>
#include <opencv2/imgproc.hpp>

#include "agarre/grasp/brute_force_search.hpp"
#include "agarre/grasp/grasp_search.hpp"
#include "agarre/vision/object_extractor.hpp"

namespace {

using namespace agarre;

// A plate with a bevelled corner and a notch (about 1000 external contour points), a round
// hole and a slot.
const vision::ObjectDescription& plate() {
  static const vision::ObjectDescription object = [] {
    cv::Mat image = cv::Mat::zeros(480, 640, CV_8UC1);
    const std::vector<cv::Point> outline{{150, 120}, {420, 120}, {470, 170}, {470, 330}, {330, 330},
                                         {330, 290}, {290, 290}, {290, 330}, {150, 330}};
    cv::fillPoly(image, std::vector<std::vector<cv::Point>>{outline}, 255);
    cv::circle(image, {230, 220}, 35, 0, cv::FILLED);
    cv::rectangle(image, cv::Rect(330, 190, 90, 40), 0, cv::FILLED);
    vision::ObjectExtractor extractor;
    vision::ObjectList objects;
    extractor.extract(image, objects);
    return objects.objects.at(0);
  }();
  return object;
}

grasp::SearchParams params() {
  grasp::SearchParams p;
  p.evaluation.gripper = {10.0, 0.0, 250.0};
  return p;
}

void BM_GraspSearch(benchmark::State& state) {
  cv::setNumThreads(1);
  const vision::ObjectDescription& object = plate();
  grasp::GraspSearcher searcher(params());
  grasp::SearchResult result;
  for (auto _ : state) {
    benchmark::DoNotOptimize(searcher.search(object, result));
    if (result.status != grasp::SearchStatus::ok) {
      state.SkipWithError("the search found no grasp on the plate");
      break;
    }
  }
  state.counters["contours"] = static_cast<double>(object.contours.size());
  state.counters["external_points"] = object.external().point_count();
  state.counters["regions"] = static_cast<double>(result.regions.size());
  state.counters["candidates"] = static_cast<double>(result.candidates.size());
  state.counters["quality"] = result.candidates.empty() ? -1.0 : result.candidates.front().evaluation.quality;
}
BENCHMARK(BM_GraspSearch)->Unit(benchmark::kMicrosecond)->Repetitions(9)->ReportAggregatesOnly(true);

void BM_GraspSearchExhaustiveRefinement(benchmark::State& state) {
  cv::setNumThreads(1);
  grasp::SearchParams p = params();
  p.exhaustive_refinement = true;
  grasp::GraspSearcher searcher(p);
  grasp::SearchResult result;
  for (auto _ : state) benchmark::DoNotOptimize(searcher.search(plate(), result));
  state.counters["quality"] = result.candidates.empty() ? -1.0 : result.candidates.front().evaluation.quality;
}
BENCHMARK(BM_GraspSearchExhaustiveRefinement)->Unit(benchmark::kMicrosecond)->Repetitions(5)->ReportAggregatesOnly(true);

void BM_BruteForce(benchmark::State& state) {
  cv::setNumThreads(1);
  const int stride = static_cast<int>(state.range(0));
  grasp::BruteForceResult result;
  for (auto _ : state) {
    result = grasp::brute_force_search(plate(), params(), stride);
    benchmark::DoNotOptimize(result);
  }
  state.counters["pairs"] = static_cast<double>(result.pairs_evaluated);
  state.counters["quality"] = result.best ? result.best->evaluation.quality : -1.0;
}
BENCHMARK(BM_BruteForce)->Arg(1)->Arg(3)->Unit(benchmark::kMillisecond)->Repetitions(5)->ReportAggregatesOnly(true);

}  // namespace

BENCHMARK_MAIN();
