// An image chain (issue 2): a 640x480 demo.image_source and 10 filters alternating
// demo.invert and demo.scale, stepped by the executor. Reports the time per cycle and the
// heap allocations per cycle in steady state (operator new and cv::Mat buffers), which must
// be 0; compares with the same OpenCV calls made directly on preallocated matrices.
#include <benchmark/benchmark.h>

#include <opencv2/core.hpp>
#include <opencv2/imgproc.hpp>

#include "agarre/host/executor.hpp"
#include "agarre/host/task.hpp"
#include "agarre/host/xml_loader.hpp"
#include "allocation_counter.hpp"
#include "bench_task.hpp"
#include "image_chain.hpp"

namespace {

using namespace agarre;

constexpr int kFilters = 10;
constexpr int kWarmUpCycles = 10;

void BM_ExecutorImageChain(benchmark::State& state) {
  alloc::count_mat_allocations();
  auto loaded = bench::load_task(alloc::image_chains_xml(1, kFilters, 1), "image_chain.xml");
  if (!loaded.task) {
    state.SkipWithError(("image chain did not load: " + loaded.diags.str()).c_str());
    return;
  }
  auto& task = loaded.task;
  Executor ex(*task);
  if (!ex.start()) {
    state.SkipWithError("the image chain did not start");
    return;
  }
  std::uint64_t cycle = 0;
  for (; cycle < kWarmUpCycles; ++cycle) ex.step_cycle(static_cast<double>(cycle) * 0.04);
  const alloc::AllocationCount before = alloc::allocations_so_far();
  for (auto _ : state) {
    ex.step_cycle(static_cast<double>(cycle) * 0.04);
    ++cycle;
  }
  const alloc::AllocationCount used = alloc::allocations_so_far() - before;
  if (!ex.failures().empty()) state.SkipWithError("a component failed");
  ex.stop();
  const auto cycles = static_cast<double>(state.iterations());
  state.counters["allocs_per_cycle"] = static_cast<double>(used.total()) / cycles;
  state.counters["new_per_cycle"] = static_cast<double>(used.operator_new) / cycles;
  state.counters["mat_buffers_per_cycle"] = static_cast<double>(used.mat_buffers) / cycles;
}

// The same pixel work without the framework: what the chain costs when nothing but OpenCV runs.
void BM_DirectOpenCvChain(benchmark::State& state) {
  cv::Mat source(480, 640, CV_8UC1);
  std::vector<cv::Mat> stages;  // one buffer per filter, as each output has its own
  for (int f = 0; f < kFilters; ++f) stages.emplace_back(480, 640, CV_8UC1);
  double t = 0.0;
  for (auto _ : state) {
    source = cv::Scalar(40);
    const cv::Point c(static_cast<int>(320 + 160 * std::cos(t)), static_cast<int>(240 + 120 * std::sin(t)));
    cv::circle(source, c, 40, cv::Scalar(220), cv::FILLED);
    const cv::Mat* in = &source;
    for (int f = 0; f < kFilters; ++f) {
      if (f % 2 == 0) cv::bitwise_not(*in, stages[f]);
      else in->convertTo(stages[f], -1, 0.9, 10.0);
      in = &stages[f];
    }
    benchmark::DoNotOptimize(stages.back().data);
    t += 0.04;
  }
}

}  // namespace

BENCHMARK(BM_ExecutorImageChain)->Repetitions(5)->ReportAggregatesOnly(true)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_DirectOpenCvChain)->Repetitions(5)->ReportAggregatesOnly(true)->Unit(benchmark::kMicrosecond);

BENCHMARK_MAIN();
