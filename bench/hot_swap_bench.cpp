// Hot swap (issue 9, target: request to first cycle on the new code under 20 ms).
//
// Latency of one request from HotSwap::submit() to the end of the first cycle that runs the new
// code, with the run loop applying it at once (the wait for the next cycle boundary, up to one
// period, is not included; the timeline below includes it):
//   set     a parameter: a new instance of the same type, state handed over
//   swap    another implementation with the same ports (demo.lowpass <-> demo.gain)
//   reload  a rebuilt library: agarre_demo.so copied to a temporary search folder and reloaded
//           (copy staged beside it, loaded, every component it made replaced, old build unmapped)
// And a 25 Hz wall-clock run of ~10 s with a request every 0.5 s (set, swap, reload in turn)
// from another thread, as `agarre run --control` gets them: overruns and missed cycles.
#include <benchmark/benchmark.h>
#include <spdlog/spdlog.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <functional>
#include <iterator>
#include <memory>
#include <stdexcept>
#include <string>
#include <thread>
#include <vector>

#include "agarre/host/executor.hpp"
#include "agarre/host/hot_swap.hpp"
#include "agarre/host/task.hpp"
#include "agarre/host/xml_loader.hpp"
#include "bench_paths.hpp"

namespace {

using namespace agarre;
namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;

// ramp -> filter (low-pass) -> scale -> monitor: four components, all from agarre_demo.so.
std::string task_text(double period_s) {
  return R"(<?xml version="1.0"?>
<task name="hot_swap_bench">
  <clock mode="wall" period=")" +
         std::to_string(period_s) + R"("/>
  <component id="source" type="demo.ramp"><param name="amplitude" value="0.5"/></component>
  <component id="filter" type="demo.lowpass"><param name="alpha" value="0.3"/></component>
  <component id="scale" type="demo.gain"><param name="gain" value="2"/></component>
  <component id="monitor" type="demo.monitor"><param name="target" value="1000"/></component>
  <connect from="source.value" to="filter.in"/>
  <connect from="filter.out" to="scale.in"/>
  <connect from="scale.out" to="monitor.value"/>
</task>
)";
}

// A private search folder holding a copy of the in-tree demo plugin (the library to reload).
class DemoCopy {
 public:
  DemoCopy() : dir_(fs::temp_directory_path() / ("agarre_bench_hot_swap_" + std::to_string(::getpid()))) {
    fs::create_directories(dir_);
    fs::copy_file(fs::path(agarre::bench::plugin_dir()) / "agarre_demo.so", dir_ / "agarre_demo.so",
                  fs::copy_options::overwrite_existing);
  }
  ~DemoCopy() {
    std::error_code ec;
    fs::remove_all(dir_, ec);
  }
  const fs::path& dir() const { return dir_; }

 private:
  fs::path dir_;
};

struct Run {
  explicit Run(const DemoCopy& demo, double period_s = 0.04, bool start = true) {
    host = std::make_unique<PluginHost>();
    host->add_search_path(demo.dir());
    if (auto why = host->load_library(demo.dir() / "agarre_demo.so")) throw std::runtime_error(*why);
    Diagnostics diags;
    const TaskDef def = load_task_text(task_text(period_s), "hot_swap_bench.xml", diags);
    task = Task::build(def, *host, {}, diags);
    if (!task) throw std::runtime_error(diags.str());
    executor = std::make_unique<Executor>(*task);
    if (start)
      if (auto st = executor->start(); !st) throw std::runtime_error(st.message);
    swap = std::make_unique<HotSwap>(*task, *executor, *host);
  }
  ~Run() {
    swap.reset();
    if (executor->started()) executor->stop();
  }
  void cycle() { executor->step_cycle(static_cast<double>(executor->cycle()) * task->settings().period_s); }

  std::unique_ptr<PluginHost> host;  // first: destroyed last
  std::unique_ptr<Task> task;
  std::unique_ptr<Executor> executor;
  std::unique_ptr<HotSwap> swap;
};

double percentile(std::vector<double> v, double q) {
  if (v.empty()) return 0.0;
  std::sort(v.begin(), v.end());
  return v[std::min(v.size() - 1, static_cast<std::size_t>(q * static_cast<double>(v.size())))];
}

// Times `commands(i)` from submit() to the end of the first cycle on the new code.
void measure(benchmark::State& state, const std::function<std::string(std::size_t)>& command) {
  spdlog::set_level(spdlog::level::warn);  // HotSwap logs every applied request at info
  DemoCopy demo;
  Run run(demo);
  for (int i = 0; i < 10; ++i) run.cycle();
  std::vector<double> latencies;
  std::size_t i = 0;
  for (auto _ : state) {
    const auto t0 = Clock::now();
    auto reply = run.swap->submit(command(i++), "bench");
    run.swap->apply_pending();
    run.cycle();
    const double dt = std::chrono::duration<double>(Clock::now() - t0).count();
    state.SetIterationTime(dt);
    latencies.push_back(dt);
    if (reply.get().rfind("ok: ", 0) != 0) {
      state.SkipWithError("a request was refused");
      break;
    }
  }
  state.counters["median_ms"] = percentile(latencies, 0.5) * 1e3;
  state.counters["p99_ms"] = percentile(latencies, 0.99) * 1e3;
  state.counters["max_ms"] = percentile(latencies, 1.0) * 1e3;
}

void BM_SetLatency(benchmark::State& state) {
  measure(state, [](std::size_t i) { return std::string(i % 2 ? "set filter alpha 0.3" : "set filter alpha 0.6"); });
}
BENCHMARK(BM_SetLatency)->UseManualTime()->Unit(benchmark::kMicrosecond)->Iterations(2000);

void BM_SwapLatency(benchmark::State& state) {
  measure(state, [](std::size_t i) { return std::string(i % 2 ? "swap filter demo.lowpass" : "swap filter demo.gain"); });
}
BENCHMARK(BM_SwapLatency)->UseManualTime()->Unit(benchmark::kMicrosecond)->Iterations(2000);

void BM_ReloadLatency(benchmark::State& state) {
  measure(state, [](std::size_t) { return std::string("reload agarre_demo.so"); });
}
BENCHMARK(BM_ReloadLatency)->UseManualTime()->Unit(benchmark::kMillisecond)->Iterations(200);

// 25 Hz for ~10 s (250 cycles) on the wall clock, a request every 0.5 s from another thread.
void BM_Timeline25Hz(benchmark::State& state) {
  constexpr double kPeriod = 0.04;
  spdlog::set_level(spdlog::level::warn);
  for (auto _ : state) {
    DemoCopy demo;
    Run run(demo, kPeriod, false);  // run() starts it
    run.task->settings().cycles = 250;
    std::atomic<bool> running{true};
    std::thread requests([&] {
      const char* const commands[] = {"set filter alpha 0.4", "swap filter demo.gain", "reload agarre_demo.so",
                                      "swap filter demo.lowpass", "set scale gain 3", "reload demo.ramp"};
      for (std::size_t i = 0; running.load(); ++i) {
        std::this_thread::sleep_for(std::chrono::milliseconds(500));
        if (running.load()) (void)run.swap->submit(commands[i % std::size(commands)], "bench");
      }
    });
    std::vector<Clock::time_point> cycle_ends;
    std::vector<std::chrono::system_clock::time_point> cycle_starts;
    std::vector<double> apply_s;
    cycle_ends.reserve(300);
    cycle_starts.reserve(300);
    // As `agarre run` does: requests are applied in the idle time, as soon as they arrive.
    run.executor->set_idle_work([&] {
      const std::size_t before = run.swap->records().size();
      const auto t0 = Clock::now();
      run.swap->apply_pending();
      if (run.swap->records().size() != before) apply_s.push_back(std::chrono::duration<double>(Clock::now() - t0).count());
    });
    const RunResult r = run.executor->run([&](const CycleReport&) {
      cycle_ends.push_back(Clock::now());
      cycle_starts.push_back(std::chrono::system_clock::now());  // the next cycle starts now
    });
    running.store(false);
    requests.join();

    // A missed cycle: the gap between two cycle ends is a period longer than it should be.
    double missed = 0.0;
    for (std::size_t i = 1; i < cycle_ends.size(); ++i) {
      const double gap = std::chrono::duration<double>(cycle_ends[i] - cycle_ends[i - 1]).count();
      if (gap > 1.5 * kPeriod) missed += std::floor(gap / kPeriod + 0.5) - 1.0;
    }
    std::vector<double> latency, to_new_cycle;
    double failed = 0.0;
    for (const auto& rec : run.swap->records()) {
      latency.push_back(rec.latency_s);
      failed += rec.ok ? 0.0 : 1.0;
      // Request to the start of the first cycle on the new code.
      const auto next = std::upper_bound(cycle_starts.begin(), cycle_starts.end(), rec.when);
      if (next != cycle_starts.end())
        to_new_cycle.push_back(rec.latency_s + std::chrono::duration<double>(*next - rec.when).count());
    }
    state.counters["cycles"] = static_cast<double>(r.cycles);
    state.counters["swaps"] = static_cast<double>(latency.size());
    state.counters["refused"] = failed;
    state.counters["overruns"] = static_cast<double>(r.overruns);
    state.counters["missed_cycles"] = missed;
    state.counters["median_cycle_ms"] = r.median_compute_s * 1e3;
    state.counters["max_cycle_ms"] = r.max_compute_s * 1e3;
    state.counters["apply_median_ms"] = percentile(apply_s, 0.5) * 1e3;
    state.counters["apply_max_ms"] = percentile(apply_s, 1.0) * 1e3;
    // Request to applied (the new code in place, in the idle time between two cycles), and
    // request to the start of the first cycle on the new code (up to one period later).
    state.counters["request_median_ms"] = percentile(latency, 0.5) * 1e3;
    state.counters["request_max_ms"] = percentile(latency, 1.0) * 1e3;
    state.counters["to_new_cycle_median_ms"] = percentile(to_new_cycle, 0.5) * 1e3;
    state.counters["to_new_cycle_max_ms"] = percentile(to_new_cycle, 1.0) * 1e3;
  }
}
BENCHMARK(BM_Timeline25Hz)->Iterations(1)->Unit(benchmark::kSecond)->UseRealTime();

}  // namespace

BENCHMARK_MAIN();
