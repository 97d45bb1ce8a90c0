// Executor overhead per component step (issue 2, target < 1 us median): a chain of 50
// components passing doubles (demo.ramp then 49 demo.gain from the in-tree plugin), stepped
// by Executor::step_cycle, against the same components stepped by a bare loop and against a
// chain of plain virtual calls with no framework at all.
#include <benchmark/benchmark.h>

#include <memory>
#include <string>
#include <vector>

#include "agarre/host/executor.hpp"
#include "agarre/host/task.hpp"
#include "agarre/host/xml_loader.hpp"
#include "bench_paths.hpp"

namespace {

using namespace agarre;

constexpr int kChainLength = 50;

std::string gain_chain_xml() {
  std::string x = "<task name=\"gain_chain\">\n  <clock mode=\"free\" period=\"0.01\"/>\n"
                  "  <component id=\"c0\" type=\"demo.ramp\"/>\n";
  for (int i = 1; i < kChainLength; ++i) {
    const std::string id = "c" + std::to_string(i);
    x += "  <component id=\"" + id + "\" type=\"demo.gain\"><param name=\"gain\" value=\"1.0001\"/></component>\n";
    x += "  <connect from=\"c" + std::to_string(i - 1) + (i == 1 ? ".value" : ".out") + "\" to=\"" + id + ".in\"/>\n";
  }
  return x + "</task>\n";
}

// The loaded gain chain; the host outlives the task whose components it made.
struct GainChain {
  PluginHost host;
  std::unique_ptr<Task> task;
};

std::unique_ptr<GainChain> load_gain_chain(benchmark::State& state) {
  auto chain = std::make_unique<GainChain>();
  Diagnostics diags;
  chain->host.add_search_path(agarre::bench::plugin_dir());
  const TaskDef def = load_task_text(gain_chain_xml(), "gain_chain.xml", diags);
  chain->host.discover(diags);
  chain->task = Task::build(def, chain->host, {}, diags);
  if (!chain->task || chain->task->nodes().size() != kChainLength) {
    state.SkipWithError(("gain chain did not load: " + diags.str()).c_str());
    return nullptr;
  }
  return chain;
}

void report_steps(benchmark::State& state) {
  state.counters["per_step"] = benchmark::Counter(kChainLength, benchmark::Counter::kIsIterationInvariantRate |
                                                                    benchmark::Counter::kInvert);
}

// The whole framework path: clear outputs, StepContext, exception guard, latch, signals.
void BM_ExecutorGainChain(benchmark::State& state) {
  auto chain = load_gain_chain(state);
  if (!chain) return;
  Executor ex(*chain->task);
  if (!ex.start()) {
    state.SkipWithError("the gain chain did not start");
    return;
  }
  double t = 0.0;
  for (auto _ : state) {
    ex.step_cycle(t);
    t += 0.01;
  }
  const auto* out = chain->task->nodes().back().component->find_output("out");
  benchmark::DoNotOptimize(out->present());
  if (!ex.failures().empty()) state.SkipWithError("a component failed");
  ex.stop();
  report_steps(state);
}

// The same plugin components with the executor taken away: begin_cycle and step in order.
void BM_BareLoopGainChain(benchmark::State& state) {
  auto chain = load_gain_chain(state);
  if (!chain) return;
  struct NoSignals final : SignalSink {
    void raise(std::string_view, std::string_view) override {}
  } sink;
  std::vector<Component*> ordered;
  for (auto i : chain->task->order()) ordered.push_back(chain->task->nodes()[i].component.get());
  for (auto* c : ordered)
    if (!c->start()) state.SkipWithError("a component did not start");
  std::uint64_t cycle = 0;
  for (auto _ : state) {
    const double t = static_cast<double>(cycle) * 0.01;
    const StepContext ctx(cycle, t, 0.01, sink);
    for (auto* c : ordered) {
      c->begin_cycle(Stamp{cycle, t});
      c->step(ctx);
    }
    ++cycle;
  }
  for (auto* c : ordered) c->stop();
  report_steps(state);
}

// No framework: 50 objects behind a virtual call, each reading its predecessor's value.
class Stage {
 public:
  virtual ~Stage() = default;
  virtual void step(double time_s) = 0;
  double value = 0.0;
};

class RampStage final : public Stage {
 public:
  void step(double time_s) override { value = time_s; }
};

class GainStage final : public Stage {
 public:
  GainStage(const Stage& in, double gain) : in_(in), gain_(gain) {}
  void step(double) override { value = gain_ * in_.value; }

 private:
  const Stage& in_;
  double gain_;
};

void BM_PlainVirtualChain(benchmark::State& state) {
  std::vector<std::unique_ptr<Stage>> stages;
  stages.push_back(std::make_unique<RampStage>());
  for (int i = 1; i < kChainLength; ++i) stages.push_back(std::make_unique<GainStage>(*stages.back(), 1.0001));
  double t = 0.0;
  for (auto _ : state) {
    for (auto& s : stages) s->step(t);
    benchmark::DoNotOptimize(stages.back()->value);
    t += 0.01;
  }
  report_steps(state);
}

}  // namespace

BENCHMARK(BM_ExecutorGainChain)->Repetitions(5)->ReportAggregatesOnly(true);
BENCHMARK(BM_BareLoopGainChain)->Repetitions(5)->ReportAggregatesOnly(true);
BENCHMARK(BM_PlainVirtualChain)->Repetitions(5)->ReportAggregatesOnly(true);

BENCHMARK_MAIN();
