// Runs a task cycle by cycle: components step in topological order (or level by level on
// a thread pool), delayed connections latch at the end of each cycle, signals are
// collected in a deterministic order, failures are reported without stopping the host.
#pragma once

#include <atomic>
#include <chrono>
#include <condition_variable>
#include <functional>
#include <memory>
#include <mutex>
#include <string>
#include <vector>

#include "agarre/host/sequencing.hpp"
#include "agarre/host/task.hpp"

namespace agarre {

struct StepFailure {
  std::string component;
  std::uint64_t cycle = 0;
  std::string what;
};

struct CycleReport {
  std::uint64_t cycle = 0;
  double time_s = 0.0;
  double compute_s = 0.0;  // wall time spent stepping this cycle
  bool overrun = false;    // wall clock: the cycle did not fit in its period
};

struct RunResult {
  std::uint64_t cycles = 0;
  double time_s = 0.0;          // task clock at the end
  std::string stop_reason;      // "cycles", "duration", "done signal from x", "interrupted", "failure in x"
  std::vector<StepFailure> failures;
  std::vector<Signal> signals;  // raised signals in cycle then execution order (the first
                                // Executor::kMaxKeptSignals of them)
  std::uint64_t dropped_signals = 0;  // signals beyond that limit, counted only
  std::uint64_t overruns = 0;
  double median_compute_s = 0.0;  // over the last Executor::kTimingWindow cycles
  double max_compute_s = 0.0;
  // The task's <sequencer>: its outcome (a terminal state ends the run) and state history.
  std::optional<SequencerReport> sequencer;
  bool ok() const { return failures.empty(); }
};

class DagRunner;

class Executor {
 public:
  static constexpr std::size_t kMaxKeptSignals = 100000;
  static constexpr std::size_t kTimingWindow = 4096;

  explicit Executor(Task& task);
  ~Executor();
  Executor(const Executor&) = delete;
  Executor& operator=(const Executor&) = delete;

  // Starts every component in order; on a refusal stops those already started.
  Status start();
  // One cycle at task time `time_s` (cycle numbers count from 0).
  void step_cycle(double time_s);
  void stop();
  // start(), cycles until a stop condition, stop().
  RunResult run(const std::function<void(const CycleReport&)>& on_cycle = {});
  // Asks a running run() to stop after the current cycle (signal handlers, control channel).
  void request_stop(std::string reason);
  // Work done by run() between two cycles (the hot swap): before every cycle, and, while a
  // wall clock waits for the next period, as soon as wake() is called from any thread, so
  // that a request is applied in the idle time rather than at the end of the wait.
  void set_idle_work(std::function<void()> work) { idle_work_ = std::move(work); }
  void wake();

  // Replaces a component between two cycles, handing its state over when it exports one.
  // `options` and `not_carried` as for Task::prepare_replacement. Nothing changes on failure.
  std::optional<std::string> replace(std::size_t node, ComponentHandle replacement,
                                     const Task::ReplacementOptions& options = {},
                                     std::vector<std::string>* not_carried = nullptr);
  bool started() const { return started_; }

  std::uint64_t cycle() const { return cycle_; }
  const std::vector<Signal>& last_cycle_signals() const { return cycle_signals_; }
  const std::vector<StepFailure>& failures() const { return failures_; }
  // Called for every signal as cycles complete (a sequencer subscribes here).
  void on_signal(std::function<void(const Signal&)> cb) { signal_callbacks_.push_back(std::move(cb)); }

  // Activation mask: an inactive node is not stepped; its outputs are absent, so downstream
  // sees absence. Set between cycles (it takes effect at the next one); the same with any
  // number of threads. The task's sequencer sets it at every change of state.
  void set_active(std::size_t node, bool active) { active_.at(node) = active; }
  bool active(std::size_t node) const { return active_.at(node) != 0; }
  // The task's sequencer, running beside the cycles (null without <sequencer>).
  SequencerRun* sequencer() { return sequencer_.get(); }
  const SequencerRun* sequencer() const { return sequencer_.get(); }
  // Called at every change of state of the sequencer (the console's progress lines).
  void on_transition(std::function<void(const SequencerTransition&)> cb) {
    if (sequencer_) sequencer_->on_transition(std::move(cb));
  }

 private:
  class NodeSink;
  void step_node(std::size_t i, const StepContext& base);
  void watch_steps();  // the watchdog thread's loop (run() starts it when there is a deadline)
  void finish_cycle();
  void apply_sequencer_mask();

  Task& task_;
  std::vector<std::unique_ptr<NodeSink>> sinks_;
  std::unique_ptr<DagRunner> runner_;
  std::uint64_t cycle_ = 0;
  double time_s_ = 0.0;
  bool started_ = false;
  std::vector<Signal> cycle_signals_;
  std::vector<Signal> all_signals_;
  std::uint64_t dropped_signals_ = 0;
  std::vector<StepFailure> failures_;
  std::vector<std::uint64_t> failure_counts_;
  std::mutex failure_mutex_;
  std::vector<std::function<void(const Signal&)>> signal_callbacks_;
  std::function<void()> idle_work_;
  std::mutex wake_mutex_;
  std::condition_variable wake_cv_;
  bool wake_pending_ = false;
  std::atomic<bool> stop_requested_{false};
  std::string stop_reason_;
  std::mutex stop_mutex_;
  std::vector<char> active_;  // per node; char, not vector<bool>: worker threads read it
  std::unique_ptr<SequencerRun> sequencer_;
  // When each node's step began (steady clock, ns; 0 while not stepping): the watchdog reads it.
  std::unique_ptr<std::atomic<std::int64_t>[]> step_began_ns_;
  // Per node, the instance whose first step is over: a first step (after start or a swap) may
  // do one-time work (shader compilation, a first search), so the deadline applies from the second.
  std::vector<const Component*> first_step_done_;
  std::vector<std::int64_t> hang_logged_ns_;  // the step start the watchdog last logged, per node (its thread only)
  std::mutex watchdog_mutex_;
  std::condition_variable watchdog_cv_;
  bool watchdog_stop_ = false;
};

}  // namespace agarre
