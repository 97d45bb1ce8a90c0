// Primary visual perception (thesis §4.2: binarize, extract, smooth, sample, select) on one
// 640x480 image holding one object with a hole, against OpenCV's bare Otsu threshold +
// findContours on the same image. Prints both medians and their ratio at the end; the issue's
// target is a ratio of at most 2. Runs on one core (cv::setNumThreads(1)) so that the numbers
// compare with the single-core baseline. Also times the chain in a window around the
// object (active sensing), for information.
#include <cstdio>
#include <map>
#include <string>
#include <vector>

#include <benchmark/benchmark.h>
#include <opencv2/core.hpp>
#include <opencv2/imgproc.hpp>

#include "agarre/vision/histogram_valley_binarizer.hpp"
#include "agarre/vision/object_extractor.hpp"
#include "agarre/vision/object_selection.hpp"
#include "bench_scene.hpp"

namespace {

using namespace agarre::vision;
using agarre::bench::scene;

void BM_PrimaryPerception(benchmark::State& state) {
  HistogramValleyBinarizer binarizer({}, Polarity::automatic);
  ObjectExtractor extractor;
  cv::Mat binary;
  ObjectList objects;
  const SelectionParams selection{SelectionCriterion::largest, false};
  for (auto _ : state) {
    const BinarizationResult binarized = binarizer.binarize(scene(), binary);
    const ExtractionResult extracted = extractor.extract(binary, objects);
    const auto selected = select_object(objects, selection);
    benchmark::DoNotOptimize(selected);
    if (!binarized.ok || !extracted.ok || !selected || objects.objects[*selected].holes().size() != 1) {
      state.SkipWithError("the scene did not give one object with one hole");
      break;
    }
  }
}

// The same in a window around the object, as active sensing (thesis §7.3) feeds back. The
// object fills half the window, so the polarity is set (found on the first, full frame).
void BM_PrimaryPerceptionInWindow(benchmark::State& state) {
  HistogramValleyBinarizer binarizer({}, Polarity::dark_objects);
  ObjectExtractor extractor;
  cv::Mat binary;
  ObjectList objects;
  const cv::Rect window(187, 135, 290, 230);  // the object's bounding box and 20 px around
  const SelectionParams selection{SelectionCriterion::largest, false};
  for (auto _ : state) {
    const BinarizationResult binarized = binarizer.binarize(scene(), binary, window);
    const ExtractionResult extracted = extractor.extract(binary, window, objects);
    const auto selected = select_object(objects, selection);
    benchmark::DoNotOptimize(selected);
    if (!binarized.ok || !extracted.ok || !selected || objects.objects[*selected].touches_border) {
      state.SkipWithError("the window did not hold the whole object");
      break;
    }
  }
}

void BM_OtsuFindContoursBaseline(benchmark::State& state) {
  cv::Mat binary;
  std::vector<std::vector<cv::Point>> contours;
  std::vector<cv::Vec4i> hierarchy;
  for (auto _ : state) {
    cv::threshold(scene(), binary, 0, 255, cv::THRESH_BINARY_INV | cv::THRESH_OTSU);
    cv::findContours(binary, contours, hierarchy, cv::RETR_CCOMP, cv::CHAIN_APPROX_NONE);
    benchmark::DoNotOptimize(contours.data());
  }
}

constexpr int repetitions = 15;
BENCHMARK(BM_PrimaryPerception)->Unit(benchmark::kMicrosecond)->Repetitions(repetitions)->ReportAggregatesOnly(true);
BENCHMARK(BM_PrimaryPerceptionInWindow)->Unit(benchmark::kMicrosecond)->Repetitions(repetitions)->ReportAggregatesOnly(true);
BENCHMARK(BM_OtsuFindContoursBaseline)->Unit(benchmark::kMicrosecond)->Repetitions(repetitions)->ReportAggregatesOnly(true);

// Console output as usual, and the medians kept for the ratio.
class MedianReporter : public benchmark::ConsoleReporter {
 public:
  void ReportRuns(const std::vector<Run>& runs) override {
    for (const Run& run : runs) {
      if (run.aggregate_name == "median") {
        real_us[run.run_name.function_name] = run.GetAdjustedRealTime();
        cpu_us[run.run_name.function_name] = run.GetAdjustedCPUTime();
      }
    }
    ConsoleReporter::ReportRuns(runs);
  }
  std::map<std::string, double> real_us;  // medians
  std::map<std::string, double> cpu_us;
};

}  // namespace

int main(int argc, char** argv) {
  cv::setNumThreads(1);
  // Repetitions of the benchmarks interleaved, so that a burst of load on a shared machine
  // does not fall on one side of the ratio only (a flag given on the command line wins).
  std::vector<char*> args(argv, argv + argc);
  std::string interleave = "--benchmark_enable_random_interleaving=true";
  args.insert(args.begin() + 1, interleave.data());
  int count = static_cast<int>(args.size());
  benchmark::Initialize(&count, args.data());
  argc = count;
  argv = args.data();
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
  MedianReporter reporter;
  benchmark::RunSpecifiedBenchmarks(&reporter);
  benchmark::Shutdown();
  // CPU time as well as wall-clock time: on a loaded machine the wall clock includes waiting.
  for (const auto* medians : {&reporter.real_us, &reporter.cpu_us}) {
    const auto perception = medians->find("BM_PrimaryPerception");
    const auto baseline = medians->find("BM_OtsuFindContoursBaseline");
    if (perception == medians->end() || baseline == medians->end()) continue;
    std::printf("%s: median primary perception %.1f us, median Otsu + findContours %.1f us, ratio %.2f (target <= 2)\n",
                medians == &reporter.real_us ? "wall clock" : "CPU time", perception->second, baseline->second,
                perception->second / baseline->second);
  }
  return 0;
}
