#include "agarre/host/task.hpp"

#include <algorithm>
#include <filesystem>
#include <queue>
#include <set>

#include "agarre/host/sequencing.hpp"
#include "agarre/host/xml_loader.hpp"

namespace agarre {

namespace {

std::string describe(const TaskNode& n) { return "component '" + n.path + "' (" + n.type + ")"; }

template <class Ports>
std::vector<std::string> port_names(const Ports& ports) {
  std::vector<std::string> out;
  for (const auto& p : ports) out.push_back(p->name());
  return out;
}

std::string port_hint(const std::string& word, const std::vector<std::string>& names, const char* what) {
  auto h = did_you_mean(word, names);
  if (!h.empty()) return h;
  return names.empty() ? std::string("it has no ") + what : std::string(what) + ": " + join(names);
}

// The type an output will carry: dynamic outputs take what configure() declared.
TypeTag output_type(const OutputBase& o) {
  if (o.is_dynamic()) return static_cast<const DynamicOutput&>(o).declared_type();
  return o.type();
}

// The outermost composite that exports input `port` of node `node`, and the exported name.
std::optional<std::pair<const FlatComposite*, std::string>> outermost_export(const FlatGraph* flat, std::size_t node,
                                                                             const std::string& port) {
  if (!flat) return std::nullopt;
  std::optional<std::pair<const FlatComposite*, std::string>> best;
  for (const auto& fc : flat->composites) {
    if (best && best->first->path.size() <= fc.path.size()) continue;
    for (const auto& [name, targets] : fc.input_targets)
      if (std::find(targets.begin(), targets.end(), std::pair<std::size_t, std::string>(node, port)) != targets.end()) {
        best.emplace(&fc, name);
        break;
      }
  }
  return best;
}

// A composite parameter mapped to a parameter its component does not have is a mistake in
// the composite file: reported there, once, whether or not a value is set. The values given
// for it are dropped so that they are not reported again at each use.
void check_parameter_mappings(FlatGraph& g, const PluginHost& host, Diagnostics& diags) {
  for (const auto& fc : g.composites) {
    for (const auto& p : fc.def->params) {
      for (const auto& t : p.targets) {
        const auto node = g.find_node(fc.path + "/" + t.component);
        if (node == g.nodes.size()) continue;  // an inner composite's parameter, or reported by flatten
        const ComponentType* type = host.find(g.nodes[node].type);
        if (!type) continue;  // reported when instantiated
        std::vector<std::string> names;
        for (const auto& spec : type->manifest.parameters) names.push_back(spec.name);
        if (std::find(names.begin(), names.end(), t.port) != names.end()) continue;
        diags.error(p.where, "parameter '" + p.name + "' maps to '" + t.str() + "', but " + type->type_name +
                                 " has no parameter '" + t.port + "'",
                    port_hint(t.port, names, "parameters"));
        auto& ps = g.nodes[node].params;
        ps.erase(std::remove_if(ps.begin(), ps.end(), [&](const ParamAssignment& a) { return a.name == t.port; }), ps.end());
      }
    }
  }
}

// Instantiates a node, sets its parameters and configures it; false on any error.
bool instantiate(const FlatNode& fn, PluginHost& host, TaskNode& out, Diagnostics& diags) {
  out.path = fn.path;
  out.type = fn.type;
  out.where = fn.where;
  const ComponentType* type = host.find(fn.type);
  if (!type) {
    std::string hint = did_you_mean(fn.type, host.type_names());
    const auto failed = host.failed_libraries();
    if (hint.empty() && !failed.empty())
      hint = "plugin libraries with load errors: " + join(failed) + "; see the warnings above or run 'agarre plugins -v'";
    if (hint.empty()) hint = "run 'agarre plugins' to list the known types";
    diags.error(fn.type_where.file.empty() ? fn.where : fn.type_where,
                "unknown component type '" + fn.type + "' for component '" + fn.path + "'", hint);
    return false;
  }
  std::string error;
  out.component = host.create(fn.type, error);
  if (!out.component) {
    diags.error(fn.where, describe(out) + ": " + error);
    return false;
  }
  out.component->set_path(fn.path);
  bool ok = true;
  for (const auto& p : fn.params) {
    const ParamSpec* spec = out.component->find_parameter(p.name);
    if (!spec) {
      std::vector<std::string> names;
      for (const auto& s : type->manifest.parameters) names.push_back(s.name);
      diags.error(p.where, "unknown parameter '" + p.name + "' for " + describe(out), port_hint(p.name, names, "parameters"));
      ok = false;
      continue;
    }
    if (auto e = out.component->set_parameter_text(p.name, p.value)) {
      diags.error(p.where, "parameter '" + p.name + "' of " + describe(out) + ": " + e->message,
                  "expects " + std::string(to_string(spec->type)) + (spec->constraint_text().empty() ? "" : " " + spec->constraint_text()));
      ok = false;
    }
  }
  if (!ok) return false;
  try {
    if (auto st = out.component->configure(); !st) {
      diags.error(fn.where, describe(out) + " refused its configuration: " + st.message);
      return false;
    }
  } catch (const std::exception& e) {
    diags.error(fn.where, describe(out) + " threw while configuring: " + e.what());
    return false;
  }
  if (as_sequencer(out.component.get())) {
    diags.error(fn.where, "'" + fn.type + "' is a sequencer, not a component (component '" + fn.path + "')",
                "bind it with <sequencer name=\"...\" type=\"" + fn.type + "\"> (docs/task-xml.md#sequencer)");
    return false;
  }
  const auto diffs = interface_differences(type->manifest, out.component->interface_info(), false);
  if (!diffs.empty()) {
    diags.error(fn.where, describe(out) + " does not match its manifest (" + type->library.string() + "): " + join(diffs, "; "),
                "ports and parameters must be declared in the constructor");
    return false;
  }
  return true;
}

}  // namespace

std::size_t Task::find(std::string_view path) const {
  for (std::size_t i = 0; i < nodes_.size(); ++i)
    if (nodes_[i].path == path) return i;
  return nodes_.size();
}

std::unique_ptr<Task> Task::from_file(const std::string& path, PluginHost& host,
                                      const std::vector<ParamOverride>& overrides, Diagnostics& diags) {
  return from_definition(load_task_file(path, diags), host, overrides, diags);
}

std::unique_ptr<Task> Task::from_definition(const TaskDef& def, PluginHost& host, const std::vector<ParamOverride>& overrides,
                                            Diagnostics& diags) {
  for (const auto& p : def.plugin_paths) host.add_search_path(p);
  host.discover(diags);
  return build(def, host, overrides, diags);
}

std::unique_ptr<Task> Task::build(const TaskDef& def, PluginHost& host, const std::vector<ParamOverride>& overrides,
                                  Diagnostics& diags) {
  FlatGraph g = flatten(def, diags);
  apply_overrides(g, overrides, diags);
  check_parameter_mappings(g, host, diags);
  std::unique_ptr<Task> task(new Task());
  task->settings_ = TaskSettings{def.name, def.clock, def.period_s, 0, def.cycles, def.duration_s, def.threads, def.on_error, def.step_deadline_s,
                                def.realtime_priority};
  task->nodes_.resize(g.nodes.size());
  bool all_made = true;
  for (std::size_t i = 0; i < g.nodes.size(); ++i) all_made &= instantiate(g.nodes[i], host, task->nodes_[i], diags);
  task->edges_ = std::move(g.edges);
  // Wire what exists even when some nodes failed, to report connection errors as well.
  const bool wired = task->wire(diags, &g, def.open_inputs);
  const bool scheduled = task->schedule(diags);
  if (def.clock == ClockMode::lockstep && !def.clock_source.empty()) {  // no source: the loader said so
    const auto idx = task->find(def.clock_source);
    if (idx == task->nodes_.size()) {
      std::vector<std::string> paths;
      for (const auto& n : task->nodes_) paths.push_back(n.path);
      diags.error(def.clock_where, "lockstep clock source '" + def.clock_source + "' is not a component of this task",
                  did_you_mean(def.clock_source, paths));
    } else if (task->nodes_[idx].component && !task->nodes_[idx].component->clock_source()) {
      diags.error(def.clock_where, describe(task->nodes_[idx]) + " cannot drive a lockstep clock (it provides no simulated time)");
    } else {
      task->settings_.clock_source = idx;
    }
  }
  if (def.sequencer)
    task->sequencer_ = bind_sequencer(*def.sequencer, g, task->nodes_, task->settings_, host, diags);
  if (!all_made || !wired || !scheduled || diags.has_errors()) return nullptr;
  return task;
}

std::unique_ptr<Task> Task::assemble(std::vector<TaskNode> nodes, std::vector<FlatEdge> edges, TaskSettings settings,
                                     Diagnostics& diags) {
  std::unique_ptr<Task> task(new Task());
  task->nodes_ = std::move(nodes);
  for (auto& n : task->nodes_)
    if (n.component) n.component->set_path(n.path);
  task->edges_ = std::move(edges);
  task->settings_ = std::move(settings);
  const bool wired = task->wire(diags);
  const bool scheduled = task->schedule(diags);
  if (!wired || !scheduled) return nullptr;
  return task;
}

// Pass-through outputs take the type of what feeds the input they follow. A chain of them
// (two faults on one connection) resolves one link per round.
void Task::resolve_following_outputs() {
  for (std::size_t round = 0; round < nodes_.size(); ++round) {
    bool changed = false;
    for (const auto& e : edges_) {
      if (!nodes_[e.to].component || !nodes_[e.from].component) continue;
      const OutputBase* src = nodes_[e.from].component->find_output(e.from_port);
      if (!src || output_type(*src).is_any()) continue;
      for (const auto& o : nodes_[e.to].component->outputs()) {
        if (!o->is_dynamic()) continue;
        auto& d = static_cast<DynamicOutput&>(*o);
        if (d.follows() != e.to_port || !d.declared_type().is_any()) continue;
        const TypeTag t = output_type(*src);
        d.declare_type(std::string(t.name), t.version, t.size);
        changed = true;
      }
    }
    if (!changed) return;
  }
}

bool Task::wire(Diagnostics& diags, const FlatGraph* flat, bool open_inputs) {
  bool ok = true;
  resolve_following_outputs();
  std::vector<std::vector<const FlatEdge*>> into(nodes_.size());
  // Inputs some connection names: when that connection is wrong it is reported itself, and
  // "not connected" would only repeat it.
  std::set<std::pair<std::size_t, std::string>> named;
  if (flat) named.insert(flat->orphan_inputs.begin(), flat->orphan_inputs.end());
  for (const auto& e : edges_) named.emplace(e.to, e.to_port);
  for (const auto& e : edges_) {
    auto& src = nodes_[e.from];
    auto& dst = nodes_[e.to];
    if (!src.component || !dst.component) continue;  // already reported
    OutputBase* out = src.component->find_output(e.from_port);
    InputBase* in = dst.component->find_input(e.to_port);
    if (!out) {
      diags.error(e.where, describe(src) + " has no output '" + e.from_port + "'",
                  port_hint(e.from_port, port_names(src.component->outputs()), "outputs"));
      ok = false;
    }
    if (!in) {
      diags.error(e.where, describe(dst) + " has no input '" + e.to_port + "'",
                  port_hint(e.to_port, port_names(dst.component->inputs()), "inputs"));
      ok = false;
    }
    if (!out || !in) continue;
    for (const FlatEdge* prev : into[e.to]) {
      if (prev->to_port == e.to_port) {
        diags.error(e.where, "input '" + e.to_port + "' of " + describe(dst) + " is already connected at " + prev->where.str(),
                    "an input has one source; use an arbiter component to combine several");
        ok = false;
      }
    }
    into[e.to].push_back(&e);
    const TypeTag from_type = output_type(*out);
    if (out->is_dynamic() && from_type.is_any()) {
      const std::string& follows = static_cast<const DynamicOutput&>(*out).follows();
      diags.error(e.where, "output '" + e.from_port + "' of " + describe(src) + " has no type: " +
                               (follows.empty() ? std::string("its configure() did not declare one")
                                                : "it passes on what input '" + follows + "' reads, and that input is not connected"));
      ok = false;
      continue;
    }
    if (!in->type().is_any() && !(from_type == in->type())) {
      // Version and size only matter when the names agree (two builds of one type).
      const bool same_name = from_type.name == in->type().name;
      const auto shown = [&](const TypeTag& t) { return same_name ? t.str() : std::string(t.name); };
      diags.error(e.where, "type mismatch: output '" + e.from_port + "' of " + describe(src) + " is " + shown(from_type) +
                               ", input '" + e.to_port + "' of " + describe(dst) + " is " + shown(in->type()));
      ok = false;
      continue;
    }
    if (in->type().is_any() && e.delay > 0) {
      diags.error(e.where, "input '" + e.to_port + "' of " + describe(dst) + " accepts any type and cannot be delayed");
      ok = false;
      continue;
    }
    if (out->is_dynamic() && !out->slot()) {
      auto slot = in->make_slot();
      if (!slot) {
        diags.error(e.where, "cannot connect output '" + e.from_port + "' of " + describe(src) + " (type fixed at configure) to input '" +
                                 e.to_port + "' of " + describe(dst) + ", which accepts any type");
        ok = false;
        continue;
      }
      static_cast<DynamicOutput*>(out)->adopt_slot(std::move(slot));
    }
    in->bind(out->slot(), e.delay);
  }
  for (std::size_t i = 0; i < nodes_.size(); ++i) {
    const auto& n = nodes_[i];
    if (!n.component) continue;
    for (const auto& in : n.component->inputs()) {
      if (!in->required() || in->connected() || named.count({i, in->name()})) continue;
      // An input a composite exports is the composite's input to connect, where it is used.
      if (const auto exported = outermost_export(flat, i, in->name())) {
        if (open_inputs) continue;  // a behavior checked alone: its user connects it
        ok = false;
        const FlatComposite& fc = *exported->first;
        diags.error(fc.ref->where, "required input '" + exported->second + "' of composite '" + fc.path + "' (" + fc.ref->file + ") is not connected",
                    "connect it with <connect from=\"...\" to=\"" + fc.ref->id + "." + exported->second + "\"/>");
        continue;
      }
      ok = false;
      // Connections are written with the id local to the file that declares the component.
      const std::string local = n.path.substr(n.path.rfind('/') + 1);
      diags.error(n.where, "required input '" + in->name() + "' of " + describe(n) + " is not connected",
                  "connect it with <connect from=\"...\" to=\"" + local + "." + in->name() + "\"/>");
    }
  }
  return ok;
}

bool Task::schedule(Diagnostics& diags) {
  const std::size_t n = nodes_.size();
  bool ok = true;
  for (const auto& e : edges_)
    if (e.delay == 0 && e.from == e.to) {
      diags.error(e.where, "component '" + nodes_[e.from].path + "' feeds itself without a delay",
                  "add delay=\"1\" to make it a feedback connection");
      ok = false;
    }
  // The undelayed edges between different nodes; self-loops are reported above.
  const auto orders = [](const FlatEdge& e) { return e.delay == 0 && e.from != e.to; };
  std::vector<std::vector<std::size_t>> succ(n);
  std::vector<std::size_t> indegree(n, 0);
  for (const auto& e : edges_) {
    if (!orders(e)) continue;
    succ[e.from].push_back(e.to);
    ++indegree[e.to];
  }
  // Kahn's algorithm with a min-heap on declaration index: deterministic order.
  std::priority_queue<std::size_t, std::vector<std::size_t>, std::greater<>> ready;
  std::vector<std::size_t> level(n, 0);
  for (std::size_t i = 0; i < n; ++i)
    if (indegree[i] == 0) ready.push(i);
  order_.clear();
  while (!ready.empty()) {
    const auto i = ready.top();
    ready.pop();
    order_.push_back(i);
    for (auto s : succ[i]) {
      level[s] = std::max(level[s], level[i] + 1);
      if (--indegree[s] == 0) ready.push(s);
    }
  }
  if (order_.size() != n) {
    report_cycles(diags);
    return false;
  }
  if (!ok) return false;
  std::size_t max_level = 0;
  for (auto l : level) max_level = std::max(max_level, l);
  levels_.assign(n ? max_level + 1 : 0, {});
  for (auto i : order_) levels_[level[i]].push_back(i);
  return true;
}

// Names every cycle without delay once. Nodes that only sit downstream of a cycle are
// peeled off first, so that each node left has a predecessor left, and walking back along
// predecessors must close a loop. Linear in nodes and edges apart from the walks.
void Task::report_cycles(Diagnostics& diags) const {
  const std::size_t n = nodes_.size();
  std::vector<std::vector<const FlatEdge*>> preds(n);
  std::vector<std::vector<std::size_t>> succ(n);
  for (const auto& e : edges_) {
    if (e.delay > 0 || e.from == e.to) continue;
    preds[e.to].push_back(&e);
    succ[e.from].push_back(e.to);
  }
  std::vector<bool> gone(n, false);
  std::vector<std::size_t> live_preds(n);
  std::vector<std::size_t> unfed;
  for (std::size_t i = 0; i < n; ++i)
    if ((live_preds[i] = preds[i].size()) == 0) unfed.push_back(i);
  const auto remove = [&](std::size_t i) {
    gone[i] = true;
    for (auto s : succ[i])
      if (!gone[s] && --live_preds[s] == 0) unfed.push_back(s);
  };
  const auto peel = [&] {
    while (!unfed.empty()) {
      const auto i = unfed.back();
      unfed.pop_back();
      if (!gone[i]) remove(i);
    }
  };
  for (peel();; peel()) {
    const auto start = static_cast<std::size_t>(std::find(gone.begin(), gone.end(), false) - gone.begin());
    if (start == n) return;
    std::vector<const FlatEdge*> back;  // edges walked backwards
    std::vector<int> seen(n, -1);
    std::size_t cur = start;
    while (seen[cur] < 0) {
      seen[cur] = static_cast<int>(back.size());
      const auto e = *std::find_if(preds[cur].begin(), preds[cur].end(), [&](const FlatEdge* x) { return !gone[x->from]; });
      back.push_back(e);
      cur = e->from;
    }
    // back[seen[cur]..] leads from cur backwards to cur: reverse it into the flow direction,
    // then start at the node declared first so that the text does not depend on the walk.
    std::vector<const FlatEdge*> loop(back.rbegin(), back.rend() - seen[cur]);
    std::rotate(loop.begin(), std::min_element(loop.begin(), loop.end(), [](const FlatEdge* a, const FlatEdge* b) { return a->from < b->from; }),
                loop.end());
    std::string text;
    std::vector<std::string> lines;
    for (const FlatEdge* e : loop) {
      text += nodes_[e->from].path + "." + e->from_port + " -> ";
      lines.push_back(e->where.str());
    }
    text += nodes_[loop.front()->from].path;
    diags.error(loop.front()->where, "cycle without delay: " + text + " (connections at " + join(lines) + ")",
                "mark one connection of the loop with delay=\"1\"");
    for (const FlatEdge* e : loop) remove(e->from);
  }
}

std::optional<std::string> Task::prepare_replacement(std::size_t index, Component& replacement,
                                                     const ReplacementOptions& options,
                                                     std::vector<std::string>* not_carried) const {
  if (index >= nodes_.size()) return "no component at index " + std::to_string(index);
  const Component& old = *nodes_[index].component;
  replacement.set_path(nodes_[index].path);
  const auto diffs = interface_differences(old.interface_info(), replacement.interface_info(), false);
  std::vector<std::string> port_diffs;
  for (const auto& d : diffs)
    if (d.rfind("parameter", 0) != 0) port_diffs.push_back(d);
  if (!port_diffs.empty()) return "the replacement's interfaces differ: " + join(port_diffs, "; ");
  if (options.carry_parameters)
    for (const auto& spec : old.interface_info().parameters) {
      if (std::find(options.keep.begin(), options.keep.end(), spec.name) != options.keep.end()) continue;
      std::string why;
      if (!replacement.find_parameter(spec.name)) why = "the replacement has no such parameter";
      else if (auto e = replacement.set_parameter(spec.name, old.parameter(spec.name))) why = e->message;
      if (!why.empty() && not_carried) not_carried->push_back(spec.name + " (" + why + ")");
    }
  try {
    if (auto st = replacement.configure(); !st) return "the replacement refused its configuration: " + st.message;
  } catch (const std::exception& e) {
    return std::string("the replacement threw while configuring: ") + e.what();
  }
  return std::nullopt;
}

ComponentHandle Task::commit_replacement(std::size_t index, ComponentHandle replacement) {
  auto& node = nodes_[index];
  Component& old = *node.component;
  // Inputs keep their sources and delay lines; consumers of outputs read the new slots.
  for (const auto& e : edges_) {
    if (e.to != index) continue;
    InputBase* nin = replacement->find_input(e.to_port);
    InputBase* oin = old.find_input(e.to_port);
    nin->bind(nodes_[e.from].component->find_output(e.from_port)->slot(), 0);
    nin->copy_delay_line_from(*oin);
  }
  for (const auto& o : old.outputs()) {
    OutputBase* nout = replacement->find_output(o->name());
    if (nout->is_dynamic() && !nout->slot() && o->is_dynamic()) {
      auto& n = static_cast<DynamicOutput&>(*nout);
      auto& d = static_cast<DynamicOutput&>(*o);
      if (n.declared_type().is_any() && !n.follows().empty())  // a pass-through keeps the type it was wired with
        n.declare_type(std::string(d.declared_type().name), d.declared_type().version, d.declared_type().size);
      n.adopt_slot(d.release_slot());
    }
  }
  for (const auto& e : edges_) {
    if (e.from != index) continue;
    nodes_[e.to].component->find_input(e.to_port)->retarget(replacement->find_output(e.from_port)->slot());
  }
  std::swap(node.component, replacement);
  return replacement;
}

}  // namespace agarre
