// The component contract (thesis §3.1): a sensor, filter or actuator with typed ports and
// documented parameters, declared in the constructor, and a lifecycle
//   configure -> start -> step, step, ... -> stop
// The kind is not declared: it follows from the ports (no inputs: sensor; no outputs:
// actuator; both: filter).
//
// Rules for implementers (checked by the contract test kit):
//  - declare every port and parameter in the constructor; the constructor is cheap and
//    acquires nothing (the host builds a prototype to read the manifest);
//  - acquire resources in configure()/start(), release them in stop() and the destructor;
//  - step() reads inputs, writes outputs; an output not written in a step is absent;
//  - refuse a bad configuration by returning Status::refuse("why, and what would be valid").
#pragma once

#include <cstdint>
#include <functional>
#include <limits>
#include <memory>
#include <stdexcept>
#include <string>
#include <type_traits>
#include <vector>

#include "agarre/interface.hpp"
#include "agarre/log.hpp"
#include "agarre/ports.hpp"
#include "agarre/signals.hpp"
#include "agarre/types/basic.hpp"

namespace agarre {

// Result of a lifecycle call. A refusal carries a message for the user.
struct [[nodiscard]] Status {
  bool ok = true;
  std::string message;
  static Status success() { return {}; }
  static Status refuse(std::string why) { return {false, std::move(why)}; }
  explicit operator bool() const { return ok; }
};

// What step() gets from the executor for one cycle.
class StepContext {
 public:
  StepContext(std::uint64_t cycle, double time_s, double period_s, SignalSink& sink)
      : cycle_(cycle), time_s_(time_s), period_s_(period_s), sink_(sink) {}
  std::uint64_t cycle() const { return cycle_; }
  double time_s() const { return time_s_; }
  double period_s() const { return period_s_; }
  // Raises a named signal for the sequencer (signal::converged, signal::lost, ...).
  void raise(std::string_view name, std::string_view detail = {}) const { sink_.raise(name, detail); }

 private:
  std::uint64_t cycle_;
  double time_s_;
  double period_s_;
  SignalSink& sink_;
};

// A component that provides the task clock in lock-step mode (a simulator).
class ClockSource {
 public:
  virtual ~ClockSource() = default;
  // Simulated time at the start of the coming cycle.
  virtual double now_s() const = 0;
};

class Component {
 public:
  Component() = default;
  Component(const Component&) = delete;
  Component& operator=(const Component&) = delete;
  virtual ~Component() = default;

  // ---- lifecycle, overridden by implementations ----
  // Parameters are set; validate them together and prepare. Ports must not change here.
  virtual Status configure() { return Status::success(); }
  virtual Status start() { return Status::success(); }
  virtual void step(const StepContext& ctx) = 0;
  virtual void stop() {}
  // Optional state hand-over for hot swap (e.g. a tracking window): bytes in a format the
  // component documents. An empty vector means "no state". A replacement receives
  // import_state() after its configure() and start(), before its first step.
  virtual std::vector<std::uint8_t> export_state() const { return {}; }
  virtual Status import_state(ByteReader& /*state*/) { return Status::success(); }
  // Non-null for a component that drives the clock in lock-step mode.
  virtual const ClockSource* clock_source() const { return nullptr; }

  // ---- introspection, used by the host ----
  InterfaceInfo interface_info() const;
  const std::vector<std::unique_ptr<InputBase>>& inputs() const { return inputs_; }
  const std::vector<std::unique_ptr<OutputBase>>& outputs() const { return outputs_; }
  InputBase* find_input(std::string_view name) const;
  OutputBase* find_output(std::string_view name) const;
  const ParamSpec* find_parameter(std::string_view name) const;
  // Sets a parameter from text; returns why it was refused (the caller adds the context).
  std::optional<ParamError> set_parameter_text(std::string_view name, std::string_view text);
  std::optional<ParamError> set_parameter(std::string_view name, const ParamValue& value);
  ParamValue parameter(std::string_view name) const;

  // Not empty for a safety component: why its parameters and implementation may not change
  // while a task runs (hot swap refuses it unless the run allows safety changes).
  const std::string& safety_role() const { return safety_role_; }

  // Path of this instance in its task ("approach/law"); empty outside a task.
  const std::string& path() const { return path_; }

  // ---- executor side ----
  void set_path(std::string p) { path_ = std::move(p); }
  void begin_cycle(const Stamp& s) {
    now_ = s;
    for (auto& o : outputs_) o->clear();
  }

 protected:
  template <PortType T>
  Input<T>& declare_input(std::string name, std::string doc, Presence presence = Presence::required) {
    return add_input(std::make_unique<Input<T>>(std::move(name), std::move(doc), presence));
  }
  AnyInput& declare_any_input(std::string name, std::string doc, Presence presence = Presence::required) {
    return add_input(std::make_unique<AnyInput>(std::move(name), std::move(doc), presence));
  }
  template <PortType T>
  Output<T>& declare_output(std::string name, std::string doc) {
    return add_output(std::make_unique<Output<T>>(std::move(name), std::move(doc), &now_));
  }
  DynamicOutput& declare_dynamic_output(std::string name, std::string doc) {
    return add_output(std::make_unique<DynamicOutput>(std::move(name), std::move(doc), &now_));
  }
  // Binds `target` to a parameter; sets it to `default_value` now. T is bool, an integer
  // type, double, std::string or std::vector<double>.
  template <class T>
  ParamSpec& declare_parameter(std::string name, T& target, T default_value, std::string doc);
  // In the constructor of a component that keeps the robot safe (a guard, a limiter): live
  // changes could loosen it while the arm moves, so the host refuses them. `why` says so.
  void declare_safety_component(std::string why) { safety_role_ = std::move(why); }
  // Host log, prefixed with this component's path.
  void log(LogLevel level, std::string_view message) const { log_message(level, path_, message); }

 private:
  struct BoundParam {
    ParamSpec spec;
    ParamValue current;
    std::function<void(const ParamValue&)> assign;
  };
  template <class P>
  P& add_input(std::unique_ptr<P> p) {
    check_new_port_name(p->name(), true);
    auto& ref = *p;
    inputs_.push_back(std::move(p));
    return ref;
  }
  template <class P>
  P& add_output(std::unique_ptr<P> p) {
    check_new_port_name(p->name(), false);
    auto& ref = *p;
    outputs_.push_back(std::move(p));
    return ref;
  }
  void check_new_port_name(const std::string& name, bool is_input) const;
  ParamSpec& add_parameter(ParamSpec spec, std::function<void(const ParamValue&)> assign);

  Stamp now_{};
  std::string path_;
  std::string safety_role_;
  std::vector<std::unique_ptr<InputBase>> inputs_;
  std::vector<std::unique_ptr<OutputBase>> outputs_;
  std::vector<BoundParam> params_;
};

template <class T>
ParamSpec& Component::declare_parameter(std::string name, T& target, T default_value, std::string doc) {
  ParamSpec spec;
  spec.name = std::move(name);
  spec.doc = std::move(doc);
  std::function<void(const ParamValue&)> assign;
  if constexpr (std::is_same_v<T, bool>) {
    spec.type = ParamType::boolean;
    spec.default_value = default_value;
    assign = [&target](const ParamValue& v) { target = std::get<bool>(v); };
  } else if constexpr (std::is_integral_v<T>) {
    spec.type = ParamType::integer;
    spec.default_value = static_cast<std::int64_t>(default_value);
    if constexpr (sizeof(T) < sizeof(std::int64_t) || std::is_unsigned_v<T>) {
      spec.min = static_cast<double>(std::numeric_limits<T>::lowest());  // what T can hold
      spec.max = static_cast<double>(std::numeric_limits<T>::max());
    }
    assign = [&target](const ParamValue& v) { target = static_cast<T>(std::get<std::int64_t>(v)); };
  } else if constexpr (std::is_floating_point_v<T>) {
    spec.type = ParamType::real;
    spec.default_value = static_cast<double>(default_value);
    assign = [&target](const ParamValue& v) { target = static_cast<T>(std::get<double>(v)); };
  } else if constexpr (std::is_same_v<T, std::string>) {
    spec.type = ParamType::text;
    spec.default_value = default_value;
    assign = [&target](const ParamValue& v) { target = std::get<std::string>(v); };
  } else if constexpr (std::is_same_v<T, std::vector<double>>) {
    spec.type = ParamType::real_list;
    spec.default_value = default_value;
    assign = [&target](const ParamValue& v) { target = std::get<std::vector<double>>(v); };
  } else {
    static_assert(sizeof(T) == 0, "parameter type must be bool, integer, double, string or vector<double>");
  }
  target = default_value;
  return add_parameter(std::move(spec), std::move(assign));
}

}  // namespace agarre
