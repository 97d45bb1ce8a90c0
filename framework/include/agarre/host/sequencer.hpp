// The sequencer plugin kind (thesis §7.3; docs/design-decisions.md, "Sequencing and concurrency"): a state
// machine a plugin exports as it exports components. It declares its states (some terminal,
// with an outcome), its events and its parameters in the constructor; the task XML binds
// states to behaviors and component signals to events (<sequencer>, docs/task-xml.md).
//
//   class GraspMission final : public agarre::Sequencer { ... };
//   AGARRE_SEQUENCER(GraspMission, "sequencing.grasp_mission", "Pre-position, approach, close, lift.")
//
// A sequencer is a Component so that it shares the plugin entry, the parameters (types,
// ranges, `agarre describe`) and the lifecycle: configure() checks the parameters, start()
// enters the initial state, stop() ends. It has no ports and is never stepped: the host
// calls process() between cycles, with the events the cycle's signals map to.
// The machine behind it may be written with anything (Boost.MSM in plugins/sequencing).
#pragma once

#include <string>
#include <string_view>
#include <type_traits>
#include <vector>

#include "agarre/plugin.hpp"

namespace agarre {

// How a mission ended; `running` for a state that is not terminal.
enum class Outcome { running, succeeded, failed };
std::string_view to_string(Outcome o);

struct SequencerState {
  std::string name;
  std::string doc;
  Outcome outcome = Outcome::running;  // succeeded or failed: a terminal state, the run ends there
  double timeout_s = 0.0;              // default timeout of the state in task time (0: none)
  bool terminal() const { return outcome != Outcome::running; }
};

struct SequencerEvent {
  std::string name;
  std::string doc;
};

// What process() did with one event.
struct SequencerStep {
  bool handled = false;  // false: the current state ignores the event
  std::string from;      // the state before
  std::string to;        // the state after (== from for a transition that stays)
};

class Sequencer : public Component {
 public:
  // The host raises this event when a state has run longer than its timeout.
  static constexpr std::string_view kTimeoutEvent = "timeout";

  ~Sequencer() override;

  // ---- implemented by machines ----
  // start() (from Component) enters the initial state; parameters are final by then.
  // Offers one event to the current state. Only names of events() are passed.
  virtual SequencerStep process(std::string_view event) = 0;
  virtual std::string current_state() const = 0;
  // Why the machine is where it is, for the run report ("'slipped' in lift_verify after 2
  // recoveries (max_retries = 2)"); may be empty while the mission runs.
  virtual std::string reason() const { return {}; }
  // The state in which the failure was decided (the signal that left it is the cause, not the
  // ones of the stop that followed); empty when unknown: the host then names the last signal
  // with a detail.
  virtual std::string failure_state() const { return {}; }

  // ---- description, for the host ----
  const std::vector<SequencerState>& states() const { return states_; }
  const std::vector<SequencerEvent>& events() const { return events_; }
  const std::string& initial_state() const { return initial_; }
  const SequencerState* find_state(std::string_view name) const;
  const SequencerEvent* find_event(std::string_view name) const;

  // Never called by the executor: a sequencer is not a node of the task graph.
  void step(const StepContext&) final {}

 protected:
  // In the constructor (timeouts may also be changed in configure()).
  SequencerState& declare_state(std::string name, std::string doc, Outcome outcome = Outcome::running);
  void declare_event(std::string name, std::string doc);
  void set_initial_state(std::string name) { initial_ = std::move(name); }
  SequencerState* find_state_mutable(std::string_view name);

 private:
  std::vector<SequencerState> states_;
  std::vector<SequencerEvent> events_;
  std::string initial_;
};

// The sequencer behind a component made by a plugin factory, or null. The type information of
// Sequencer lives in libagarre (its destructor is defined there), so the cast works across
// plugin libraries.
Sequencer* as_sequencer(Component* c);
const Sequencer* as_sequencer(const Component* c);

}  // namespace agarre

// Registers a sequencer type; the same factory list as components (one plugin entry).
#define AGARRE_SEQUENCER(CLASS, TYPE_NAME, SUMMARY)                                                 \
  static_assert(std::is_base_of_v<agarre::Sequencer, CLASS>, #CLASS " must derive from agarre::Sequencer"); \
  AGARRE_COMPONENT(CLASS, TYPE_NAME, SUMMARY)
