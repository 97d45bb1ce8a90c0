// Components defined in the tests themselves (not in a plugin), used through
// make_local_component and Task::assemble.
#pragma once

#include <stdexcept>

#include "agarre/component.hpp"
#include "agarre/host/plugin_host.hpp"

namespace agarre::test {

// Outputs the cycle number, or nothing on cycles listed as gaps.
class CycleCounter final : public Component {
 public:
  explicit CycleCounter(std::uint64_t gap_every = 0) : gap_every_(gap_every) {}
  void step(const StepContext& ctx) override {
    if (gap_every_ && ctx.cycle() % gap_every_ == gap_every_ - 1) return;
    out.set(static_cast<double>(ctx.cycle()));
  }
  Output<double>& out = declare_output<double>("out", "cycle number");

 private:
  std::uint64_t gap_every_;
};

// out = a + b (b optional); records the order in which instances step.
class Adder final : public Component {
 public:
  explicit Adder(std::vector<std::string>* trace = nullptr, std::string name = {}) : trace_(trace), name_(std::move(name)) {}
  void step(const StepContext&) override {
    if (trace_) trace_->push_back(name_);
    const double* x = a.get();
    if (!x) return;
    out.set(*x + (b.get() ? *b.get() : 0.0));
  }
  Input<double>& a = declare_input<double>("a", "first");
  Input<double>& b = declare_input<double>("b", "second", Presence::optional);
  Output<double>& out = declare_output<double>("out", "sum");

 private:
  std::vector<std::string>* trace_;
  std::string name_;
};

// Stores what it receives.
class Sink final : public Component {
 public:
  void step(const StepContext& ctx) override {
    const double* v = in.get();
    values.push_back(v ? *v : -1.0);
    if (v) stamps.push_back(in.stamp());
    (void)ctx;
  }
  Input<double>& in = declare_input<double>("in", "value", Presence::optional);
  std::vector<double> values;  // -1 for absent
  std::vector<Stamp> stamps;
};

// Throws on the given cycle (or every cycle when throw_on == -1) after writing its output.
class Thrower final : public Component {
 public:
  explicit Thrower(long throw_on) : throw_on_(throw_on) {}
  void step(const StepContext& ctx) override {
    out.set(1.0);  // written first: the executor must clear it when the step throws
    if (throw_on_ < 0 || ctx.cycle() == static_cast<std::uint64_t>(throw_on_)) throw std::runtime_error("sensor unplugged");
  }
  Input<double>& in = declare_input<double>("in", "value", Presence::optional);
  Output<double>& out = declare_output<double>("out", "always 1 unless the step throws");

 private:
  long throw_on_;
};

// A simulator-like clock: time advances by dt_s in each step.
class SimClock final : public Component, public ClockSource {
 public:
  explicit SimClock(double dt_s) : dt_s_(dt_s) {}
  void step(const StepContext& ctx) override {
    time.set(ctx.time_s());
    now_ += dt_s_;
  }
  double now_s() const override { return now_; }
  const ClockSource* clock_source() const override { return this; }
  Output<double>& time = declare_output<double>("time", "simulated time");

 private:
  double dt_s_;
  double now_ = 0.0;
};

inline TaskNode node(std::string path, ComponentHandle c) {
  return TaskNode{std::move(path), "test.local", SourceLocation{"test", 0}, std::move(c)};
}

inline FlatEdge edge(std::size_t from, std::string out, std::size_t to, std::string in, unsigned delay = 0) {
  return FlatEdge{from, std::move(out), to, std::move(in), delay, SourceLocation{"test", 0}};
}

}  // namespace agarre::test
