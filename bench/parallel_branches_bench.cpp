// Parallel branches (issue 2): two independent image chains, left and right, each a
// 640x480 demo.image_source and 10 filters, with the task's thread count 1 or 2. Task
// computes the levels (one component of each chain per level); with 2 threads the executor
// runs each level on its thread pool.
#include <benchmark/benchmark.h>

#include <opencv2/core.hpp>
#include <thread>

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

void BM_LeftRightImageChains(benchmark::State& state) {
  alloc::count_mat_allocations();
  auto loaded = bench::load_task(alloc::image_chains_xml(2, kFilters, 1), "left_right.xml");
  if (!loaded.task) {
    state.SkipWithError(("left/right chains did not load: " + loaded.diags.str()).c_str());
    return;
  }
  auto& task = loaded.task;
  task->settings().threads = static_cast<unsigned>(state.range(0));  // read by the Executor's constructor
  Executor ex(*task);
  if (!ex.start()) {
    state.SkipWithError("the chains did not start");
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
  state.counters["threads"] = static_cast<double>(state.range(0));
  state.counters["levels"] = static_cast<double>(task->levels().size());
  state.counters["allocs_per_cycle"] = static_cast<double>(used.total()) / static_cast<double>(state.iterations());
}

}  // namespace

// Real time: with 2 threads the main thread's CPU time leaves out the worker's half.
BENCHMARK(BM_LeftRightImageChains)
    ->ArgName("threads")
    ->Arg(1)
    ->Arg(2)
    ->Repetitions(5)
    ->ReportAggregatesOnly(true)
    ->UseRealTime()
    ->Unit(benchmark::kMicrosecond);

int main(int argc, char** argv) {
  benchmark::AddCustomContext("hardware_threads", std::to_string(std::thread::hardware_concurrency()));
  benchmark::AddCustomContext("opencv_threads", std::to_string(cv::getNumThreads()));
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
