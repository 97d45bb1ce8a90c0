// Scalar signal components: a ramp sensor, gain, sum, first-order low-pass and a
// threshold monitor that raises signals, and a console actuator.
#include <algorithm>
#include <cmath>
#include <cstdio>

#include "agarre/plugin.hpp"

namespace agarre::demo {

//            +--------+
//            |  ramp  |--> value
//            +--------+
class Ramp final : public Component {
 public:
  Ramp() {
    declare_parameter("offset", offset_, 0.0, "Value at time 0");
    declare_parameter("slope", slope_, 1.0, "Change per second of task time").units("1/s");
    declare_parameter("amplitude", amplitude_, 0.0, "Amplitude of a sine added to the ramp").at_least(0.0);
    declare_parameter("frequency_hz", frequency_hz_, 1.0, "Frequency of that sine").range(0.0, 1000.0).units("Hz");
  }
  void step(const StepContext& ctx) override {
    value_.set(offset_ + slope_ * ctx.time_s() + amplitude_ * std::sin(2 * M_PI * frequency_hz_ * ctx.time_s()));
  }

 private:
  Output<double>& value_ = declare_output<double>("value", "offset + slope * t + amplitude * sin(2 pi f t)");
  double offset_, slope_, amplitude_, frequency_hz_;
};

//           +--------+
//   in ---->|  gain  |--> out
//           +--------+
class Gain final : public Component {
 public:
  Gain() { declare_parameter("gain", gain_, 1.0, "Multiplier").range(-1e6, 1e6); }
  void step(const StepContext&) override {
    if (const double* v = in_.get()) out_.set(gain_ * *v);  // absent in, absent out
  }

 private:
  Input<double>& in_ = declare_input<double>("in", "Value to scale");
  Output<double>& out_ = declare_output<double>("out", "gain * in");
  double gain_;
};

//           +---------+
//   in ---->|  limit  |--> out     in clamped to [-limit, limit]
//           +---------+
// A safety component (a speed limiter stands for it): hot swap refuses live changes to it.
class Limit final : public Component {
 public:
  Limit() {
    declare_safety_component("it bounds the value sent on; a live change could loosen the bound");
    declare_parameter("limit", limit_, 1.0, "Largest magnitude passed on").range(0.0, 1e6);
  }
  void step(const StepContext&) override {
    if (const double* v = in_.get()) out_.set(std::clamp(*v, -limit_, limit_));
  }

 private:
  Input<double>& in_ = declare_input<double>("in", "Value to bound");
  Output<double>& out_ = declare_output<double>("out", "in clamped to [-limit, limit]");
  double limit_;
};

//           +-------+
//    a ---->|  sum  |--> out
//   (b) --->|       |
//           +-------+
class Sum final : public Component {
 public:
  void step(const StepContext&) override {
    const double* a = a_.get();
    if (!a) return;
    const double* b = b_.get();
    out_.set(*a + (b ? *b : 0.0));
  }

 private:
  Input<double>& a_ = declare_input<double>("a", "First term");
  Input<double>& b_ = declare_input<double>("b", "Second term (0 when absent or unconnected)", Presence::optional);
  Output<double>& out_ = declare_output<double>("out", "a + b");
};

//           +-----------+
//    in --->|  lowpass  |--> out
//           +-----------+
// State hand-over: the filter state (8 bytes, a double) moves to a replacement.
class LowPass final : public Component {
 public:
  LowPass() {
    declare_parameter("alpha", alpha_, 0.5, "Smoothing factor: out += alpha * (in - out)").range(0.0, 1.0);
  }
  Status start() override {
    primed_ = false;
    return Status::success();
  }
  void step(const StepContext&) override {
    const double* v = in_.get();
    if (!v) return;
    state_ = primed_ ? state_ + alpha_ * (*v - state_) : *v;
    primed_ = true;
    out_.set(state_);
  }
  std::vector<std::uint8_t> export_state() const override {
    std::vector<std::uint8_t> out;
    if (!primed_) return out;
    ByteWriter w(out);
    w.put<double>(state_);
    return out;
  }
  Status import_state(ByteReader& r) override {
    state_ = r.get<double>();
    primed_ = true;
    return Status::success();
  }

 private:
  Input<double>& in_ = declare_input<double>("in", "Raw value");
  Output<double>& out_ = declare_output<double>("out", "Smoothed value");
  double alpha_;
  double state_ = 0.0;
  bool primed_ = false;
};

//             +-----------+
//   value --->|  monitor  |--> exceeded
//             +-----------+
// Raises `converged` when |value - target| <= tolerance and `done` after `done_after`
// such cycles in a row (0: never), `failed` when the value is absent for too long.
class Monitor final : public Component {
 public:
  Monitor() {
    declare_parameter("target", target_, 0.0, "Value to converge to");
    declare_parameter("tolerance", tolerance_, 0.01, "Convergence band half-width").at_least(0.0);
    declare_parameter("done_after", done_after_, 0, "Cycles in band before raising 'done' (0: never)").range(0, 1e9);
  }
  Status start() override {
    in_band_ = 0;
    return Status::success();
  }
  void step(const StepContext& ctx) override {
    const double* v = value_.get();
    if (!v) {
      ctx.raise(signal::lost, "no value");
      return;
    }
    const bool inside = std::abs(*v - target_) <= tolerance_;
    exceeded_.set(!inside);
    if (!inside) {
      in_band_ = 0;
      return;
    }
    if (in_band_++ == 0) ctx.raise(signal::converged);
    if (done_after_ > 0 && in_band_ == done_after_) ctx.raise(signal::done, "converged for " + std::to_string(in_band_) + " cycles");
  }

 private:
  Input<double>& value_ = declare_input<double>("value", "Monitored value");
  Output<bool>& exceeded_ = declare_output<bool>("exceeded", "True while outside the band");
  double target_, tolerance_;
  int done_after_;
  int in_band_ = 0;
};

//              +-----------+
//   value ---->|  console  |
//              +-----------+
class Console final : public Component {
 public:
  Console() {
    declare_parameter("every", every_, 25, "Print one value every this many cycles").range(1, 1e9);
    declare_parameter("label", label_, std::string("value"), "Text printed before the value");
  }
  void step(const StepContext& ctx) override {
    if (ctx.cycle() % static_cast<std::uint64_t>(every_) != 0) return;
    if (const double* v = value_.get())
      std::printf("  cycle %6llu  t=%7.3f s  %s = %.6f\n", static_cast<unsigned long long>(ctx.cycle()), ctx.time_s(),
                  label_.c_str(), *v);
    else
      std::printf("  cycle %6llu  t=%7.3f s  %s absent\n", static_cast<unsigned long long>(ctx.cycle()), ctx.time_s(), label_.c_str());
    std::fflush(stdout);
  }

 private:
  Input<double>& value_ = declare_input<double>("value", "Value to print", Presence::optional);
  int every_;
  std::string label_;
};

}  // namespace agarre::demo

AGARRE_COMPONENT(agarre::demo::Ramp, "demo.ramp", "Ramp-plus-sine signal source.")
AGARRE_COMPONENT(agarre::demo::Gain, "demo.gain", "Multiplies a value by a constant gain.")
AGARRE_COMPONENT(agarre::demo::Limit, "demo.limit", "Clamps a value to [-limit, limit]: a safety component that refuses live changes.")
AGARRE_COMPONENT(agarre::demo::Sum, "demo.sum", "Adds two values (the second is optional).")
AGARRE_COMPONENT(agarre::demo::LowPass, "demo.lowpass", "First-order low-pass filter with state hand-over.")
AGARRE_COMPONENT(agarre::demo::Monitor, "demo.monitor", "Raises converged/done/lost signals from a value band.")
AGARRE_COMPONENT(agarre::demo::Console, "demo.console", "Prints a value every N cycles.")
