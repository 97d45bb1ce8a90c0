// A sequencer bound to a task (the <sequencer> element, thesis §7.3) and run beside the
// executor: the cycle's component signals become the machine's events, each state switches the
// task's behaviors on and off (an activation mask applied between cycles), a state's timeout
// raises the machine's `timeout` event, and a terminal state ends the run with its outcome.
// The history of states is kept for the run report.
#pragma once

#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "agarre/host/flat_graph.hpp"
#include "agarre/host/plugin_host.hpp"
#include "agarre/host/sequencer.hpp"
#include "agarre/signals.hpp"

namespace agarre {

struct TaskNode;
struct TaskSettings;

// Made when the task is loaded: the configured machine and what the XML bound to it.
struct SequencerBinding {
  std::string name;  // <sequencer name>
  std::string type;
  SourceLocation where;
  ComponentHandle machine;  // a Sequencer, configured
  // Per machine state (index as in states()): which nodes step, and the timeout (0: none).
  std::vector<std::vector<bool>> active;
  std::vector<double> timeout_s;
  std::vector<bool> always_active;  // nodes named in no state
  // A signal that raises an event: `component` is a node path, a composite path (any node
  // inside it) or "*" (any).
  struct Source {
    std::string component;
    std::string signal;
    std::string event;
  };
  std::vector<Source> sources;

  Sequencer& sequencer() const { return *as_sequencer(machine.get()); }
  std::size_t state_index(std::string_view state) const;  // states().size() when unknown
};

// Checks the <sequencer> element against the machine, the nodes and the composites of the task
// and makes the binding; every problem goes to `diags` (file:line). Null on errors.
std::shared_ptr<SequencerBinding> bind_sequencer(const SequencerDecl& decl, const FlatGraph& graph,
                                                 const std::vector<TaskNode>& nodes, const TaskSettings& settings,
                                                 PluginHost& host, Diagnostics& diags);

// One change of state, as the console and the report show it.
struct SequencerTransition {
  std::string from;
  std::string to;
  std::string event;
  std::string signal;     // the signal that raised the event ("timeout" for a timeout)
  std::string component;  // who raised it (the sequencer's name for a timeout)
  std::string detail;
  std::uint64_t cycle = 0;  // the cycle whose signal caused it; `to` runs from the next one
  double time_s = 0.0;
};

struct StateVisit {
  std::string state;
  std::uint64_t entered_cycle = 0;
  double entered_time_s = 0.0;
  // How it was left (absent for the state the run ended in).
  std::optional<SequencerTransition> left;
};

struct SequencerReport {
  std::string name;
  std::string type;
  std::string outcome = "unfinished";  // "succeeded", "failed" (a terminal state), "unfinished"
  std::string reason;                  // the machine's reason, or why the run stopped before
  std::string final_state;
  std::vector<StateVisit> history;
};

class SequencerRun {
 public:
  explicit SequencerRun(const SequencerBinding& binding);
  // start() of the machine: enters its initial state at task time `time_s`.
  Status start(double time_s);
  void stop();
  // After a cycle: offers the cycle's signals in order, then checks the state's timeout.
  void end_of_cycle(const std::vector<Signal>& signals, std::uint64_t cycle, double time_s);
  // The nodes that step in the current state.
  const std::vector<bool>& mask() const;
  bool started() const { return started_; }
  bool finished() const { return finished_; }
  const SequencerReport& report() const { return report_; }
  // The report with an unfinished mission's reason filled in.
  SequencerReport final_report(const std::string& stop_reason) const;
  void on_transition(std::function<void(const SequencerTransition&)> cb) { callbacks_.push_back(std::move(cb)); }
  // What the state's nodes wait for, asked when a state times out and added to the timeout's
  // detail (the executor's describe_starvation).
  void on_timeout_describe(std::function<std::string()> describe) { describe_waiting_ = std::move(describe); }

 private:
  void offer(const std::string& event, const Signal& cause);
  const SequencerBinding& binding_;
  std::size_t state_ = 0;
  bool started_ = false;
  bool finished_ = false;
  bool timeout_raised_ = false;  // once per visit
  SequencerReport report_;
  std::vector<std::function<void(const SequencerTransition&)>> callbacks_;
  std::function<std::string()> describe_waiting_;
};

// `agarre describe` of a sequencer type: states, events, initial state.
std::string describe_sequencer_text(const Sequencer& s);
// True when `type` makes sequencers (builds one instance to see).
bool is_sequencer_type(const ComponentType& type);

}  // namespace agarre
