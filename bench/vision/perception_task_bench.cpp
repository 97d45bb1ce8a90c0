// Primary perception as a task (issue 3): vision.still_image -> behaviors/primary_perception.xml
// (vision.binarize_histogram -> vision.extract_objects -> vision.select_object), loaded from XML
// and driven by agarre::Executor, per cycle:
//   - on the whole 640x480 image, and with active sensing (thesis §7.3): select.roi fed back
//     with delay="1" to the sensor, so every cycle after the first searches only the window;
//   - the stereo pair: two such branches (left and right) on one and on two threads.
// The scene is the one of agarre_vision_perception_bench, written to a PNG at start-up.
#include <benchmark/benchmark.h>

#include <cstdio>
#include <filesystem>
#include <string>

#include <opencv2/imgcodecs.hpp>

#include "agarre/host/executor.hpp"
#include "bench_scene.hpp"
#include "bench_task.hpp"

namespace {

using namespace agarre;

constexpr int kWarmUpCycles = 5;

const std::string& scene_file() {
  static const std::string file = [] {
    const auto path = std::filesystem::temp_directory_path() / "agarre_perception_bench_scene.png";
    cv::imwrite(path.string(), bench::scene());
    return path.string();
  }();
  return file;
}

// One perception branch named `side`; with `active`, its window is fed back one cycle late.
std::string branch_xml(const std::string& side, bool active) {
  std::string xml = "  <component id=\"" + side + "_camera\" type=\"vision.still_image\">\n"
                    "    <param name=\"file\" value=\"" + scene_file() + "\"/>\n"
                    "    <param name=\"camera\" value=\"" + side + "\"/>\n  </component>\n"
                    "  <behavior id=\"" + side + "_perception\" file=\"" AGARRE_SOURCE_DIR "/behaviors/primary_perception.xml\">\n"
                    "    <param name=\"polarity\" value=\"dark_objects\"/>\n  </behavior>\n"
                    "  <connect from=\"" + side + "_camera.image\" to=\"" + side + "_perception.image\"/>\n";
  if (active) xml += "  <connect from=\"" + side + "_perception.roi\" to=\"" + side + "_camera.roi\" delay=\"1\"/>\n";
  return xml;
}

std::string task_xml(bool stereo, bool active, unsigned threads) {
  std::string xml = "<task name=\"perception_bench\">\n  <clock mode=\"free\" period=\"0.04\"/>\n"
                    "  <executor threads=\"" + std::to_string(threads) + "\"/>\n";
  xml += branch_xml("left", active);
  if (stereo) xml += branch_xml("right", active);
  return xml + "</task>\n";
}

void run_cycles(benchmark::State& state, const std::string& xml) {
  auto loaded = bench::load_task(xml, "perception_bench.xml");
  if (!loaded.task) {
    state.SkipWithError(("the task did not load: " + loaded.diags.str()).c_str());
    return;
  }
  Executor ex(*loaded.task);
  if (!ex.start()) {
    state.SkipWithError("the task did not start");
    return;
  }
  std::uint64_t cycle = 0;
  for (; cycle < kWarmUpCycles; ++cycle) ex.step_cycle(static_cast<double>(cycle) * 0.04);
  for (auto _ : state) {
    ex.step_cycle(static_cast<double>(cycle++) * 0.04);
    if (!ex.failures().empty()) {
      state.SkipWithError(ex.failures().front().what.c_str());
      break;
    }
  }
  ex.stop();
}

void BM_PerceptionTaskWholeImage(benchmark::State& state) { run_cycles(state, task_xml(false, false, 1)); }
void BM_PerceptionTaskActiveSensing(benchmark::State& state) { run_cycles(state, task_xml(false, true, 1)); }
void BM_StereoPerceptionTask(benchmark::State& state) {
  run_cycles(state, task_xml(true, false, static_cast<unsigned>(state.range(0))));
}

constexpr int kRepetitions = 9;
BENCHMARK(BM_PerceptionTaskWholeImage)->Unit(benchmark::kMicrosecond)->Repetitions(kRepetitions)->ReportAggregatesOnly(true);
BENCHMARK(BM_PerceptionTaskActiveSensing)->Unit(benchmark::kMicrosecond)->Repetitions(kRepetitions)->ReportAggregatesOnly(true);
BENCHMARK(BM_StereoPerceptionTask)->Arg(1)->Arg(2)->ArgName("threads")->Unit(benchmark::kMicrosecond)
    ->Repetitions(kRepetitions)->ReportAggregatesOnly(true)->UseRealTime();

}  // namespace

int main(int argc, char** argv) {
  // OpenCV keeps its default thread count. cv::setNumThreads(1) would serialize the two
  // branches: OpenCV 4.6 then runs every parallel_for_ body (calcHist's, for one) through
  // one shared pool, and the left and right branches queue for it (measured: 2 executor
  // threads 1.0x faster than one with it, 1.6x without it). Inside a branch OpenCV runs
  // serially anyway when its pool is busy with the other branch.
  benchmark::Initialize(&argc, argv);
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
