#include "agarre/host/sequencer.hpp"

#include <algorithm>
#include <stdexcept>
#include <utility>

namespace agarre {

std::string_view to_string(Outcome o) {
  switch (o) {
    case Outcome::running: return "running";
    case Outcome::succeeded: return "succeeded";
    case Outcome::failed: return "failed";
  }
  return "running";
}

// Defined here, not inline: the type information of Sequencer is then emitted once, in
// libagarre, and as_sequencer() recognises sequencers made by any plugin library.
Sequencer::~Sequencer() = default;

const SequencerState* Sequencer::find_state(std::string_view name) const {
  const auto it = std::find_if(states_.begin(), states_.end(), [&](const SequencerState& s) { return s.name == name; });
  return it == states_.end() ? nullptr : &*it;
}

SequencerState* Sequencer::find_state_mutable(std::string_view name) {
  return const_cast<SequencerState*>(std::as_const(*this).find_state(name));
}

const SequencerEvent* Sequencer::find_event(std::string_view name) const {
  const auto it = std::find_if(events_.begin(), events_.end(), [&](const SequencerEvent& e) { return e.name == name; });
  return it == events_.end() ? nullptr : &*it;
}

SequencerState& Sequencer::declare_state(std::string name, std::string doc, Outcome outcome) {
  // A mistake of the machine's author, met when the host builds the prototype.
  if (find_state(name)) throw std::logic_error("state '" + name + "' is declared twice");
  states_.push_back({std::move(name), std::move(doc), outcome, 0.0});
  return states_.back();
}

void Sequencer::declare_event(std::string name, std::string doc) {
  if (find_event(name)) throw std::logic_error("event '" + name + "' is declared twice");
  events_.push_back({std::move(name), std::move(doc)});
}

Sequencer* as_sequencer(Component* c) { return dynamic_cast<Sequencer*>(c); }
const Sequencer* as_sequencer(const Component* c) { return dynamic_cast<const Sequencer*>(c); }

}  // namespace agarre
