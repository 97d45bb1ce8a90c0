// Runs one plugin component the way a task does, but alone: every input fed by a silent
// source (an output that is never written, so every input is absent), dynamic outputs
// captured as raw bytes, stepped by the real Executor. The contract checks compare what
// such harnesses produce.
#pragma once

#include <cstdint>
#include <memory>
#include <stdexcept>
#include <string>
#include <string_view>
#include <variant>
#include <vector>

#include "agarre/host/executor.hpp"
#include "agarre/host/plugin_host.hpp"

namespace agarre::contract {

// "--set type.param=value": a parameter the runner gives every instance of `type`.
struct Setting {
  std::string type;
  std::string param;
  std::string value;
  std::string str() const { return type + "." + param + "=" + value; }
};
// Parses "type.param=value" (the type name itself contains dots: the last one separates
// the parameter); returns why the text is not one.
std::variant<Setting, std::string> parse_setting(std::string_view text);

// What went wrong while building or running a harness, in words for the test report.
struct HarnessError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

// One output after one cycle.
struct OutputSample {
  std::string port;
  bool present = false;
  Stamp stamp{};
  std::string type;  // type of the value's slot, as "name vN (size bytes)"
  bool serializable = false;
  std::vector<std::uint8_t> bytes;  // serialized value, when present and serializable
};

// Everything observable of the component under test after one cycle.
struct CycleSample {
  std::uint64_t cycle = 0;
  std::vector<OutputSample> outputs;
  std::vector<std::string> signals;   // "name: detail", in order
  std::vector<std::string> failures;  // StepFailure::what of the component under test
  std::vector<std::string> problems;  // outputs present with a type or stamp they must not have
};

enum class InputFeed {
  all_silent,           // every input bound to a silent source
  optional_unconnected  // only required inputs bound; optional inputs left unconnected
};

class Harness {
 public:
  static constexpr double kPeriodS = 0.04;
  static constexpr const char* kPath = "under_test";
  static constexpr const char* kThrowerPath = "thrower";
  static constexpr const char* kThrowerMessage = "deliberate failure of the contract kit's throwing neighbour";

  // Creates `type` from `host`, applies the settings for it, configures it and builds the
  // task around it; with `throwing_neighbour`, adds a sensor whose step always throws.
  // Throws HarnessError saying what failed (and what to pass with --set when configure()
  // refuses). `host` must outlive the harness.
  Harness(PluginHost& host, const std::string& type, const std::vector<Setting>& settings, InputFeed feed,
          bool throwing_neighbour = false);
  ~Harness();
  Harness(const Harness&) = delete;
  Harness& operator=(const Harness&) = delete;

  // Executor::start(); throws HarnessError when a component refuses.
  void start();
  // One executor cycle at time cycle * kPeriodS; returns what the component did.
  CycleSample step();
  void stop();

  Component& component() const;
  const Executor& executor() const { return *executor_; }
  const Task& task() const { return *task_; }

 private:
  std::string type_;
  InterfaceInfo manifest_;
  std::unique_ptr<Task> task_;
  std::unique_ptr<Executor> executor_;
  std::size_t node_ = 0;
  std::size_t failures_seen_ = 0;
};

// The first difference between two runs in words ("cycle 3, output 'out': ..."), or "".
std::string first_difference(const std::vector<CycleSample>& a, const std::vector<CycleSample>& b);

// Lines of /proc/self/maps that map `file` (0 when it is not mapped).
std::size_t count_mappings(const std::string& file);

}  // namespace agarre::contract
