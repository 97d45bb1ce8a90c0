#include "agarre/host/sequencing.hpp"

#include <algorithm>
#include <sstream>

#include "agarre/host/task_node.hpp"

namespace agarre {

namespace {

// `pattern` names `path` itself or a composite that contains it; "*" names every component.
bool covers(std::string_view pattern, std::string_view path) {
  if (pattern == "*" || pattern == path) return true;
  return path.size() > pattern.size() && path.substr(0, pattern.size()) == pattern && path[pattern.size()] == '/';
}

std::string seconds_text(double s) {
  std::ostringstream os;
  os << s;
  return os.str();
}

std::vector<std::string> state_names(const Sequencer& s) {
  std::vector<std::string> out;
  for (const auto& st : s.states()) out.push_back(st.name);
  return out;
}

std::vector<std::string> event_names(const Sequencer& s) {
  std::vector<std::string> out;
  for (const auto& e : s.events()) out.push_back(e.name);
  return out;
}

std::string hint_or_list(const std::string& word, const std::vector<std::string>& names, const char* what) {
  auto h = did_you_mean(word, names);
  return h.empty() ? std::string(what) + ": " + join(names) : h;
}

// Sets the <param> values and configures; false on any error (reported).
bool configure_machine(const SequencerDecl& decl, Component& machine, const std::string& who, Diagnostics& diags) {
  bool ok = true;
  for (const auto& p : decl.params) {
    const ParamSpec* spec = machine.find_parameter(p.name);
    if (!spec) {
      std::vector<std::string> names;
      for (const auto& s : machine.interface_info().parameters) names.push_back(s.name);
      diags.error(p.where, "unknown parameter '" + p.name + "' for " + who,
                  names.empty() ? "it has no parameters" : hint_or_list(p.name, names, "parameters"));
      ok = false;
      continue;
    }
    if (auto e = machine.set_parameter_text(p.name, p.value)) {
      diags.error(p.where, "parameter '" + p.name + "' of " + who + ": " + e->message,
                  "expects " + std::string(to_string(spec->type)) + (spec->constraint_text().empty() ? "" : " " + spec->constraint_text()));
      ok = false;
    }
  }
  if (!ok) return false;
  try {
    if (auto st = machine.configure(); !st) {
      diags.error(decl.where, who + " refused its configuration: " + st.message);
      return false;
    }
  } catch (const std::exception& e) {
    diags.error(decl.where, who + " threw while configuring: " + e.what());
    return false;
  }
  return true;
}

std::vector<std::string> sequencer_type_names(const PluginHost& host) {
  std::vector<std::string> out;
  for (const auto* t : host.types())
    if (is_sequencer_type(*t)) out.push_back(t->type_name);
  return out;
}

}  // namespace

std::size_t SequencerBinding::state_index(std::string_view state) const {
  const auto& states = sequencer().states();
  for (std::size_t i = 0; i < states.size(); ++i)
    if (states[i].name == state) return i;
  return states.size();
}

bool is_sequencer_type(const ComponentType& type) {
  std::string error;
  const ComponentHandle c = make_instance(type, error);
  return c && as_sequencer(c.get());
}

std::shared_ptr<SequencerBinding> bind_sequencer(const SequencerDecl& decl, const FlatGraph& graph,
                                                 const std::vector<TaskNode>& nodes, const TaskSettings& settings,
                                                 PluginHost& host, Diagnostics& diags) {
  const auto errors_before = diags.error_count();
  auto b = std::make_shared<SequencerBinding>();
  b->name = decl.name;
  b->type = decl.type;
  b->where = decl.where;
  if (decl.type.empty()) return nullptr;  // the loader said so
  const ComponentType* type = host.find(decl.type);
  if (!type) {
    const auto known = sequencer_type_names(host);
    std::string hint = did_you_mean(decl.type, known);
    if (hint.empty()) hint = known.empty() ? "no sequencer type is installed; run 'agarre plugins'" : "sequencer types: " + join(known);
    diags.error(decl.where, "unknown sequencer type '" + decl.type + "' for sequencer '" + decl.name + "'", hint);
    return nullptr;
  }
  std::string error;
  b->machine = host.create(decl.type, error);
  if (!b->machine) {
    diags.error(decl.where, "sequencer '" + decl.name + "' (" + decl.type + "): " + error);
    return nullptr;
  }
  const Sequencer* seq = as_sequencer(b->machine.get());
  if (!seq) {
    const auto known = sequencer_type_names(host);
    diags.error(decl.where, "'" + decl.type + "' is a component type, not a sequencer",
                known.empty() ? "no sequencer type is installed" : "sequencer types: " + join(known));
    return nullptr;
  }
  b->machine->set_path(decl.name);
  const std::string who = "sequencer '" + decl.name + "' (" + decl.type + ")";
  // The states and events are declared in the constructor: check the binding even when a
  // parameter is wrong, so that one load reports every mistake.
  configure_machine(decl, *b->machine, who, diags);

  // What <state behaviors> and <event signal> may name: components and composites, by path.
  std::vector<std::string> paths;
  for (const auto& n : nodes) paths.push_back(n.path);
  for (const auto& c : graph.composites) paths.push_back(c.path);
  const auto exists = [&](const std::string& name) {
    return std::any_of(nodes.begin(), nodes.end(), [&](const TaskNode& n) { return covers(name, n.path); });
  };

  const auto& states = seq->states();
  std::vector<std::vector<bool>> in_state(states.size(), std::vector<bool>(nodes.size(), false));
  std::vector<bool> bound(states.size(), false);
  std::vector<bool> named(nodes.size(), false);
  b->timeout_s.resize(states.size());
  for (std::size_t i = 0; i < states.size(); ++i) b->timeout_s[i] = states[i].timeout_s;
  for (const auto& st : decl.states) {
    const auto it = std::find_if(states.begin(), states.end(), [&](const SequencerState& s) { return s.name == st.name; });
    if (it == states.end()) {
      diags.error(st.where, who + " has no state '" + st.name + "'", hint_or_list(st.name, state_names(*seq), "states"));
      continue;
    }
    const auto idx = static_cast<std::size_t>(it - states.begin());
    if (it->terminal()) {
      diags.error(st.where, "state '" + st.name + "' of " + who + " is terminal (" + std::string(to_string(it->outcome)) +
                                "): the run ends when it is entered, so it runs no behaviors",
                  "remove this <state>");
      continue;
    }
    bound[idx] = true;
    for (const auto& beh : st.behaviors) {
      if (!exists(beh)) {
        const auto hint = did_you_mean(beh, paths);
        diags.error(st.where, "state '" + st.name + "': no component or composite named '" + beh + "' in this task",
                    hint.empty() ? "name the ids of <component> and <behavior> elements of the task" : hint);
        continue;
      }
      for (std::size_t n = 0; n < nodes.size(); ++n)
        if (covers(beh, nodes[n].path)) in_state[idx][n] = named[n] = true;
    }
    if (st.timeout_s) {
      if (!seq->find_event(Sequencer::kTimeoutEvent))
        diags.error(st.where, who + " has no 'timeout' event, so state '" + st.name + "' cannot time out", "remove timeout_s");
      b->timeout_s[idx] = *st.timeout_s;
    }
  }
  for (std::size_t i = 0; i < states.size(); ++i)
    if (!bound[i] && !states[i].terminal())
      diags.error(decl.where, "state '" + states[i].name + "' of " + who + " is not bound",
                  "add <state name=\"" + states[i].name + "\" behaviors=\"...\"/>; behaviors=\"\" runs only the components named in no state");
  b->always_active.assign(nodes.size(), false);
  for (std::size_t n = 0; n < nodes.size(); ++n) b->always_active[n] = !named[n];
  b->active.assign(states.size(), b->always_active);
  for (std::size_t i = 0; i < states.size(); ++i)
    for (std::size_t n = 0; n < nodes.size(); ++n)
      if (in_state[i][n]) b->active[i][n] = true;
  if (settings.clock == ClockMode::lockstep && settings.clock_source < nodes.size() && named[settings.clock_source])
    diags.error(decl.where, "the lockstep clock source '" + nodes[settings.clock_source].path +
                                "' is named in a <state>: it must step in every state",
                "leave it out of every state's behaviors (components named in no state always step)");

  for (const auto& ev : decl.events) {
    if (!seq->find_event(ev.name)) {
      diags.error(ev.where, who + " has no event '" + ev.name + "'", hint_or_list(ev.name, event_names(*seq), "events"));
      continue;
    }
    for (const auto& ref : ev.signals) {
      if (ref.component != "*" && !exists(ref.component)) {
        const auto hint = did_you_mean(ref.component, paths);
        diags.error(ev.where, "event '" + ev.name + "': no component or composite named '" + ref.component + "' in this task",
                    hint.empty() ? "name a component or composite path, or '*' for any component" : hint);
        continue;
      }
      // Components may raise any name, so only a near miss of a standard name is suspicious.
      const std::vector<std::string> standard{std::string(signal::converged), std::string(signal::lost),
                                              std::string(signal::infeasible), std::string(signal::failed),
                                              std::string(signal::done)};
      if (std::find(standard.begin(), standard.end(), ref.signal) == standard.end())
        if (auto hint = did_you_mean(ref.signal, standard); !hint.empty())
          diags.warning(ev.where, "event '" + ev.name + "': signal '" + ref.signal + "' is not a standard signal name", hint);
      b->sources.push_back({ref.component, ref.signal, ev.name});
    }
  }
  if (diags.error_count() > errors_before) return nullptr;
  return b;
}

SequencerRun::SequencerRun(const SequencerBinding& binding) : binding_(binding) {
  report_.name = binding.name;
  report_.type = binding.type;
}

Status SequencerRun::start(double time_s) {
  Sequencer& s = binding_.sequencer();
  const std::string who = "sequencer '" + binding_.name + "' (" + binding_.type + ")";
  Status st;
  try {
    st = s.start();
  } catch (const std::exception& e) {
    st = Status::refuse(std::string("threw: ") + e.what());
  }
  if (!st) return Status::refuse(who + " did not start: " + st.message);
  const std::string state = s.current_state();
  state_ = binding_.state_index(state);
  if (state_ == s.states().size()) {
    s.stop();
    return Status::refuse(who + " started in state '" + state + "', which it does not declare");
  }
  started_ = true;
  finished_ = false;
  timeout_raised_ = false;
  report_.history = {StateVisit{state, 0, time_s, std::nullopt}};
  report_.final_state = state;
  report_.outcome = "unfinished";
  report_.reason.clear();
  return Status::success();
}

void SequencerRun::stop() {
  if (!started_) return;
  try {
    binding_.sequencer().stop();
  } catch (const std::exception&) {
    // stop() must not throw; nothing is left to undo.
  }
  started_ = false;
}

const std::vector<bool>& SequencerRun::mask() const { return binding_.active[state_]; }

void SequencerRun::end_of_cycle(const std::vector<Signal>& signals, std::uint64_t cycle, double time_s) {
  if (!started_ || finished_) return;
  // Each signal is offered, in execution order, to the state the machine is in at that moment.
  for (const Signal& sig : signals)
    for (const auto& src : binding_.sources) {
      if (finished_) return;
      if (src.signal == sig.name && covers(src.component, sig.component)) offer(src.event, sig);
    }
  const double limit = binding_.timeout_s[state_];
  if (limit > 0 && !timeout_raised_ && time_s - report_.history.back().entered_time_s >= limit - 1e-9) {
    timeout_raised_ = true;
    const std::string& state = report_.history.back().state;
    std::string detail = "no way out of '" + state + "' within " + seconds_text(limit) + " s";
    if (describe_waiting_)
      if (const std::string waiting = describe_waiting_(); !waiting.empty()) detail += "; " + waiting;
    offer(std::string(Sequencer::kTimeoutEvent), Signal{binding_.name, std::string(Sequencer::kTimeoutEvent), detail, cycle, time_s});
  }
}

void SequencerRun::offer(const std::string& event, const Signal& cause) {
  Sequencer& s = binding_.sequencer();
  SequencerStep step;
  try {
    step = s.process(event);
  } catch (const std::exception& e) {
    // The machine is broken: the mission cannot go on, and the run says why.
    finished_ = true;
    report_.outcome = std::string(to_string(Outcome::failed));
    report_.reason = "the sequencer threw on event '" + event + "': " + e.what();
    return;
  }
  if (!step.handled) return;
  const std::string to = s.current_state();
  StateVisit& current = report_.history.back();
  if (to == current.state) return;  // a transition that stays: nothing to switch
  const auto idx = binding_.state_index(to);
  if (idx == s.states().size()) {
    finished_ = true;
    report_.outcome = std::string(to_string(Outcome::failed));
    report_.reason = "the sequencer entered state '" + to + "', which it does not declare";
    return;
  }
  SequencerTransition tr{current.state, to, event, cause.name, cause.component, cause.detail, cause.cycle, cause.time_s};
  current.left = tr;
  report_.history.push_back(StateVisit{to, cause.cycle, cause.time_s, std::nullopt});
  report_.final_state = to;
  state_ = idx;
  timeout_raised_ = false;
  const SequencerState& st = s.states()[idx];
  if (st.terminal()) {
    finished_ = true;
    report_.outcome = std::string(to_string(st.outcome));
    report_.reason = s.reason();
    if (report_.reason.empty()) report_.reason = "reached '" + to + "'";
    // The signal that decided the failure says where it came from (a failed step's exception
    // text, a timeout's limit, the guard's limit): the one that left the machine's failure
    // state, else the last signal that carried a detail (not the stop's own 'finished').
    if (st.outcome == Outcome::failed) {
      const std::string decided_in = s.failure_state();
      const auto decided = std::find_if(report_.history.rbegin(), report_.history.rend(), [&](const StateVisit& visit) {
        return visit.left && !visit.left->detail.empty() && (decided_in.empty() || visit.state == decided_in);
      });
      if (decided != report_.history.rend())
        report_.reason += " (" + decided->left->component + ": " + decided->left->detail + ")";
    }
  }
  for (const auto& cb : callbacks_) cb(tr);
}

SequencerReport SequencerRun::final_report(const std::string& stop_reason) const {
  SequencerReport r = report_;
  if (r.outcome == "unfinished" && r.reason.empty())
    r.reason = "the run stopped in state '" + r.final_state + "' (" + stop_reason + ")";
  return r;
}

std::string describe_sequencer_text(const Sequencer& s) {
  std::size_t width = 0;
  for (const auto& st : s.states()) width = std::max(width, st.name.size());
  for (const auto& e : s.events()) width = std::max(width, e.name.size());
  const auto pad = [&](const std::string& n) { return n + std::string(width + 2 - n.size(), ' '); };
  std::ostringstream os;
  os << "states (initial: " << s.initial_state() << "):\n";
  for (const auto& st : s.states()) {
    os << "  " << pad(st.name) << st.doc;
    if (st.terminal()) os << " [terminal: " << to_string(st.outcome) << "]";
    if (st.timeout_s > 0) os << " [timeout " << st.timeout_s << " s]";
    os << "\n";
  }
  os << "events:\n";
  for (const auto& e : s.events()) os << "  " << pad(e.name) << e.doc << "\n";
  return os.str();
}

}  // namespace agarre
