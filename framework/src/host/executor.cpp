#include "agarre/host/executor.hpp"
#include "realtime.hpp"
#include "starvation.hpp"

#include <algorithm>
#include <cstdio>
#include <thread>

#include "agarre/log.hpp"

#include "dag_runner.hpp"

namespace agarre {

// Collects one component's signals during its step; merged in execution order afterwards
// so that parallel steps still give a deterministic signal order.
class Executor::NodeSink final : public SignalSink {
 public:
  explicit NodeSink(std::string path) : path_(std::move(path)) {}
  void raise(std::string_view name, std::string_view detail) override {
    pending.push_back(Signal{path_, std::string(name), std::string(detail), 0, 0.0});
  }
  std::vector<Signal> pending;

 private:
  std::string path_;
};

namespace {

std::string seconds(double s) {
  char text[32];
  std::snprintf(text, sizeof text, "%.2f", s);
  return text;
}

// For each node, the nodes that read its outputs without delay, each once.
std::vector<std::vector<std::size_t>> undelayed_successors(const Task& task) {
  std::vector<std::vector<std::size_t>> next(task.nodes().size());
  for (const FlatEdge& e : task.edges()) {
    if (e.delay != 0) continue;
    auto& list = next[e.from];
    if (std::find(list.begin(), list.end(), e.to) == list.end()) list.push_back(e.to);
  }
  return next;
}

}  // namespace

Executor::Executor(Task& task) : task_(task) {
  for (const auto& n : task_.nodes()) sinks_.push_back(std::make_unique<NodeSink>(n.path));
  failure_counts_.assign(task_.nodes().size(), 0);
  active_.assign(task_.nodes().size(), 1);
  step_began_ns_ = std::make_unique<std::atomic<std::int64_t>[]>(task_.nodes().size());
  hang_logged_ns_.assign(task_.nodes().size(), 0);
  first_step_done_.assign(task_.nodes().size(), nullptr);
  if (task_.sequencer()) {
    sequencer_ = std::make_unique<SequencerRun>(*task_.sequencer());
    sequencer_->on_timeout_describe([this] { return describe_starvation(task_.nodes(), active_); });
  }
  const unsigned threads = task_.settings().threads;
  std::size_t widest = 0;
  for (const auto& l : task_.levels()) widest = std::max(widest, l.size());
  if (threads > 1 && widest > 1)
    runner_ = std::make_unique<DagRunner>(undelayed_successors(task_), task_.order(), threads - 1, task_.settings().realtime_priority);
}

Executor::~Executor() {
  if (started_) stop();
}

Status Executor::start() {
  const auto& order = task_.order();
  for (std::size_t k = 0; k < order.size(); ++k) {
    const auto& node = task_.nodes()[order[k]];
    Status st;
    try {
      st = node.component->start();
    } catch (const std::exception& e) {
      st = Status::refuse(std::string("threw: ") + e.what());
    }
    if (!st) {
      for (std::size_t j = k; j-- > 0;) task_.nodes()[order[j]].component->stop();
      return Status::refuse("component '" + node.path + "' (" + node.type + ") did not start: " + st.message);
    }
  }
  if (sequencer_) {
    // The machine enters its initial state before the first cycle, at the time it will run at.
    const auto& s = task_.settings();
    const ClockSource* sim = s.clock == ClockMode::lockstep ? task_.nodes()[s.clock_source].component->clock_source() : nullptr;
    if (auto st = sequencer_->start(sim ? sim->now_s() : static_cast<double>(cycle_) * s.period_s); !st) {
      for (auto it = order.rbegin(); it != order.rend(); ++it) task_.nodes()[*it].component->stop();
      return st;
    }
    apply_sequencer_mask();
  }
  started_ = true;
  return Status::success();
}

void Executor::apply_sequencer_mask() {
  const auto& mask = sequencer_->mask();
  for (std::size_t i = 0; i < active_.size(); ++i) active_[i] = mask[i] ? 1 : 0;
}

void Executor::stop() {
  if (!started_) return;
  if (sequencer_) sequencer_->stop();
  const auto& order = task_.order();
  for (auto it = order.rbegin(); it != order.rend(); ++it) {
    try {
      task_.nodes()[*it].component->stop();
    } catch (const std::exception&) {
      // stop() must not throw; a failing stop cannot undo anything, so the others still stop.
    }
  }
  started_ = false;
}

void Executor::step_node(std::size_t i, const StepContext& base) {
  Component& c = *task_.nodes()[i].component;
  c.begin_cycle(Stamp{cycle_, time_s_});
  if (!active_[i]) return;  // outputs cleared above: absent downstream
  const StepContext ctx(base.cycle(), base.time_s(), base.period_s(), *sinks_[i]);
  const auto fail = [&](std::string what) {
    for (auto& o : c.outputs()) o->clear();  // no half-written values downstream
    sinks_[i]->raise(signal::failed, what);
    std::lock_guard<std::mutex> lock(failure_mutex_);
    ++failure_counts_[i];
    failures_.push_back({task_.nodes()[i].path, cycle_, std::move(what)});
  };
  using clock = std::chrono::steady_clock;
  const auto began = clock::now();
  step_began_ns_[i].store(std::chrono::duration_cast<std::chrono::nanoseconds>(began.time_since_epoch()).count());
  try {
    c.step(ctx);
  } catch (const std::exception& e) {
    fail(e.what());
  } catch (...) {
    fail("non-standard exception");
  }
  step_began_ns_[i].store(0);
  // A step that returns past its deadline fails too: its outputs are late, so they are dropped.
  // Not an instance's first step: on a loaded machine a first render's shader compilation alone
  // took over 1 s (fault campaign, docs/reliability.md).
  const bool first_step = first_step_done_[i] != &c;
  first_step_done_[i] = &c;
  const double deadline = task_.settings().step_deadline_s;
  if (const double took = std::chrono::duration<double>(clock::now() - began).count(); !first_step && deadline > 0 && took > deadline)
    fail("overran its deadline: the step took " + seconds(took) + " s (deadline " + seconds(deadline) + " s, <executor step_deadline>)");
}

void Executor::watch_steps() {
  using namespace std::chrono;
  const double deadline = task_.settings().step_deadline_s;
  const auto poll = duration<double>(std::clamp(deadline / 4.0, 0.01, 0.25));
  std::unique_lock lock(watchdog_mutex_);
  while (!watchdog_cv_.wait_for(lock, poll, [this] { return watchdog_stop_; })) {
    const std::int64_t now = duration_cast<nanoseconds>(steady_clock::now().time_since_epoch()).count();
    for (std::size_t i = 0; i < task_.nodes().size(); ++i) {
      const std::int64_t began = step_began_ns_[i].load();
      if (began == 0 || began == hang_logged_ns_[i] || static_cast<double>(now - began) * 1e-9 <= deadline) continue;
      hang_logged_ns_[i] = began;  // once per hung step
      log_message(LogLevel::error, task_.nodes()[i].path,
                  "watchdog: the step has been running for " + seconds(static_cast<double>(now - began) * 1e-9) +
                      " s, past its deadline of " + seconds(deadline) + " s (hung?)");
    }
  }
}

void Executor::step_cycle(double time_s) {
  time_s_ = time_s;
  struct NullSink final : SignalSink {
    void raise(std::string_view, std::string_view) override {}
  } null_sink;
  const StepContext base(cycle_, time_s, task_.settings().period_s, null_sink);
  if (runner_) {
    // The closure holds one pointer so that std::function keeps it in its small buffer:
    // capturing this and base (16 bytes) would allocate once per cycle.
    const struct {
      Executor* executor;
      const StepContext* base;
    } job{this, &base};
    runner_->run([&job](std::size_t i) { job.executor->step_node(i, *job.base); });
  } else {
    for (auto i : task_.order()) step_node(i, base);
  }
  finish_cycle();
}

void Executor::finish_cycle() {
  for (const auto& n : task_.nodes())
    for (const auto& in : n.component->inputs()) in->latch();
  cycle_signals_.clear();
  for (auto i : task_.order()) {
    for (auto& s : sinks_[i]->pending) {
      s.cycle = cycle_;
      s.time_s = time_s_;
      cycle_signals_.push_back(std::move(s));
    }
    sinks_[i]->pending.clear();
  }
  for (const auto& s : cycle_signals_) {
    for (const auto& cb : signal_callbacks_) cb(s);
    if (s.name == signal::done) request_stop("done signal from " + s.component);
    if (s.name == signal::failed && task_.settings().on_error == ErrorPolicy::stop_run)
      request_stop("failure in " + s.component + ": " + s.detail);
  }
  if (sequencer_ && sequencer_->started() && !sequencer_->finished()) {
    sequencer_->end_of_cycle(cycle_signals_, cycle_, time_s_);
    apply_sequencer_mask();  // between cycles: the next cycle steps the new state's behaviors
    if (sequencer_->finished()) {
      const auto& r = sequencer_->report();
      request_stop("sequencer '" + r.name + "' reached '" + r.final_state + "' (" + r.outcome + "): " + r.reason);
    }
  }
  // A run keeps its first kMaxKeptSignals signals for the report; later ones are counted,
  // so memory stays bounded however long the run.
  for (const auto& sig : cycle_signals_) {
    if (all_signals_.size() < kMaxKeptSignals) all_signals_.push_back(sig);
    else ++dropped_signals_;
  }
  ++cycle_;
}

void Executor::request_stop(std::string reason) {
  std::lock_guard<std::mutex> lock(stop_mutex_);
  if (!stop_requested_.exchange(true)) stop_reason_ = std::move(reason);
}

void Executor::wake() {
  {
    std::lock_guard lock(wake_mutex_);
    wake_pending_ = true;
  }
  wake_cv_.notify_one();
}

std::optional<std::string> Executor::replace(std::size_t node, ComponentHandle replacement,
                                             const Task::ReplacementOptions& options,
                                             std::vector<std::string>* not_carried) {
  if (node >= task_.nodes().size()) return "no such component";
  if (!replacement) return "no replacement given";
  if (!options.prepared)
    if (auto err = task_.prepare_replacement(node, *replacement, options, not_carried)) return err;
  if (started_) {
    Status st;
    try {
      st = replacement->start();
    } catch (const std::exception& e) {
      st = Status::refuse(std::string("threw: ") + e.what());
    }
    if (!st) return "the replacement did not start: " + st.message;
  }
  // State arrives after start(), which may reset it, and before the first step.
  const auto state = task_.nodes()[node].component->export_state();
  if (!state.empty()) {
    ByteReader r(state.data(), state.size());
    Status st;
    try {
      st = replacement->import_state(r);
    } catch (const std::exception& e) {
      st = Status::refuse(e.what());
    }
    if (!st) {
      if (started_) replacement->stop();
      return "the replacement refused the state hand-over: " + st.message;
    }
  }
  ComponentHandle old = task_.commit_replacement(node, std::move(replacement));
  if (started_) {
    try {
      old->stop();
    } catch (const std::exception&) {
      // The old instance is going away either way.
    }
  }
  return std::nullopt;
}

RunResult Executor::run(const std::function<void(const CycleReport&)>& on_cycle) {
  RunResult result;
  const auto& s = task_.settings();
  if (auto st = start(); !st) {
    result.stop_reason = st.message;
    result.failures.push_back({"", 0, st.message});
    return result;
  }
  using clock = std::chrono::steady_clock;
  const auto t0 = clock::now();
  const auto period = std::chrono::duration_cast<clock::duration>(std::chrono::duration<double>(s.period_s));
  // Cycle times of the last kTimingWindow cycles (a ring) for the median; max over all.
  std::vector<double> compute;
  compute.reserve(kTimingWindow);
  double max_compute = 0.0;
  const ClockSource* sim = s.clock == ClockMode::lockstep ? task_.nodes()[s.clock_source].component->clock_source() : nullptr;
  // Real-time scheduling for the loop's thread (the workers set their own), the normal one after.
  bool realtime = false;
  if (s.realtime_priority > 0) {
    const std::string why = use_realtime_priority(s.realtime_priority);
    realtime = why.empty();
    if (realtime)
      log_message(LogLevel::info, "executor", "running under SCHED_FIFO, priority " + std::to_string(s.realtime_priority));
    else
      log_message(LogLevel::warn, "executor",
                  "<executor realtime_priority=\"" + std::to_string(s.realtime_priority) + "\"> not applied (" + why +
                      "): the run goes on under the normal scheduler");
  }
  std::thread watchdog;
  if (s.step_deadline_s > 0) {
    watchdog_stop_ = false;
    watchdog = std::thread([this] { watch_steps(); });
  }
  while (!stop_requested_.load()) {
    if (s.cycles && cycle_ >= *s.cycles) {
      request_stop("cycles");
      break;
    }
    const double t = sim ? sim->now_s() : static_cast<double>(cycle_) * s.period_s;
    if (s.duration_s && t >= *s.duration_s - 1e-12) {
      request_stop("duration");
      break;
    }
    if (idle_work_) idle_work_();
    const auto begin = clock::now();
    const auto cycle_no = cycle_;
    step_cycle(t);
    const double dt = std::chrono::duration<double>(clock::now() - begin).count();
    if (compute.size() < kTimingWindow) compute.push_back(dt);
    else compute[cycle_no % kTimingWindow] = dt;
    max_compute = std::max(max_compute, dt);
    CycleReport rep{cycle_no, t, dt, false};
    if (s.clock == ClockMode::wall) {
      const auto deadline = t0 + period * static_cast<clock::rep>(cycle_);
      if (clock::now() > deadline) {
        rep.overrun = true;
        ++result.overruns;
      } else {
        std::unique_lock lock(wake_mutex_);
        while (wake_cv_.wait_until(lock, deadline, [&] { return wake_pending_; })) {
          wake_pending_ = false;
          lock.unlock();
          if (idle_work_) idle_work_();
          lock.lock();
        }
      }
    }
    if (on_cycle) on_cycle(rep);
  }
  if (watchdog.joinable()) {
    {
      std::lock_guard lock(watchdog_mutex_);
      watchdog_stop_ = true;
    }
    watchdog_cv_.notify_one();
    watchdog.join();
  }
  stop();
  if (realtime) use_normal_scheduling();
  result.cycles = cycle_;
  result.time_s = sim ? sim->now_s() : static_cast<double>(cycle_) * s.period_s;
  result.stop_reason = stop_reason_;
  result.failures = failures_;
  result.signals = all_signals_;
  result.dropped_signals = dropped_signals_;
  if (sequencer_) result.sequencer = sequencer_->final_report(stop_reason_);
  if (!compute.empty()) {
    std::nth_element(compute.begin(), compute.begin() + static_cast<std::ptrdiff_t>(compute.size() / 2), compute.end());
    result.median_compute_s = compute[compute.size() / 2];
    result.max_compute_s = max_compute;
  }
  return result;
}

}  // namespace agarre
