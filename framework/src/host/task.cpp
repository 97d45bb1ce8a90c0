#include "agarre/host/task.hpp"

#include <algorithm>
#include <filesystem>
#include <queue>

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
    diags.error(fn.where, "unknown component type '" + fn.type + "' for component '" + fn.path + "'", hint);
    return false;
  }
  std::string error;
  out.component = host.create(fn.type, error);
  if (!out.component) {
    diags.error(fn.where, describe(out) + ": " + error);
    return false;
  }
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
  TaskDef def = load_task_file(path, diags);
  for (const auto& p : def.plugin_paths) host.add_search_path(p);
  host.discover(diags);
  return build(def, host, overrides, diags);
}

std::unique_ptr<Task> Task::build(const TaskDef& def, PluginHost& host, const std::vector<ParamOverride>& overrides,
                                  Diagnostics& diags) {
  FlatGraph g = flatten(def, diags);
  apply_overrides(g, overrides, diags);
  std::unique_ptr<Task> task(new Task());
  task->settings_ = TaskSettings{def.name, def.clock, def.period_s, 0, def.cycles, def.duration_s, def.threads, def.on_error};
  task->nodes_.resize(g.nodes.size());
  bool all_made = true;
  for (std::size_t i = 0; i < g.nodes.size(); ++i) all_made &= instantiate(g.nodes[i], host, task->nodes_[i], diags);
  task->edges_ = std::move(g.edges);
  // Wire what exists even when some nodes failed, to report connection errors as well.
  const bool wired = task->wire(diags);
  const bool scheduled = task->schedule(diags);
  if (def.clock == ClockMode::lockstep) {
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
  if (!all_made || !wired || !scheduled || diags.has_errors()) return nullptr;
  return task;
}

std::unique_ptr<Task> Task::assemble(std::vector<TaskNode> nodes, std::vector<FlatEdge> edges, TaskSettings settings,
                                     Diagnostics& diags) {
  std::unique_ptr<Task> task(new Task());
  task->nodes_ = std::move(nodes);
  task->edges_ = std::move(edges);
  task->settings_ = std::move(settings);
  const bool wired = task->wire(diags);
  const bool scheduled = task->schedule(diags);
  if (!wired || !scheduled) return nullptr;
  return task;
}

bool Task::wire(Diagnostics& diags) {
  bool ok = true;
  std::vector<std::vector<const FlatEdge*>> into(nodes_.size());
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
      diags.error(e.where, "output '" + e.from_port + "' of " + describe(src) + " has no type: its configure() did not declare one");
      ok = false;
      continue;
    }
    if (!in->type().is_any() && !(from_type == in->type())) {
      diags.error(e.where, "type mismatch: output '" + e.from_port + "' of " + describe(src) + " is " + from_type.str() +
                               ", input '" + e.to_port + "' of " + describe(dst) + " is " + in->type().str());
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
  for (auto& n : nodes_) {
    if (!n.component) continue;
    for (const auto& in : n.component->inputs()) {
      if (in->required() && !in->connected()) {
        diags.error(n.where, "required input '" + in->name() + "' of " + describe(n) + " is not connected",
                    "connect it with <connect from=\"...\" to=\"" + n.path + "." + in->name() + "\"/>");
        ok = false;
      }
    }
  }
  return ok;
}

bool Task::schedule(Diagnostics& diags) {
  const std::size_t n = nodes_.size();
  std::vector<std::vector<std::size_t>> succ(n);
  std::vector<std::size_t> indegree(n, 0);
  for (const auto& e : edges_) {
    if (e.delay > 0 || e.from == e.to) continue;
    succ[e.from].push_back(e.to);
    ++indegree[e.to];
  }
  for (const auto& e : edges_)
    if (e.delay == 0 && e.from == e.to) {
      diags.error(e.where, "component '" + nodes_[e.from].path + "' feeds itself without a delay",
                  "add delay=\"1\" to make it a feedback connection");
      return false;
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
    // Name one cycle: walk remaining nodes along undelayed edges until a node repeats.
    std::vector<bool> done(n, false);
    for (auto i : order_) done[i] = true;
    std::size_t start = 0;
    while (done[start]) ++start;
    std::vector<const FlatEdge*> path;
    std::vector<int> seen(n, -1);
    std::size_t cur = start;
    while (seen[cur] < 0) {
      seen[cur] = static_cast<int>(path.size());
      for (const auto& e : edges_) {
        if (e.delay == 0 && e.from == cur && !done[e.to]) {
          path.push_back(&e);
          cur = e.to;
          break;
        }
      }
    }
    std::string cycle_text;
    std::vector<std::string> lines;
    for (std::size_t k = static_cast<std::size_t>(seen[cur]); k < path.size(); ++k) {
      cycle_text += nodes_[path[k]->from].path + "." + path[k]->from_port + " -> ";
      lines.push_back(path[k]->where.str());
    }
    cycle_text += nodes_[cur].path;
    diags.error(path.empty() ? nodes_[start].where : path[static_cast<std::size_t>(seen[cur])]->where,
                "cycle without delay: " + cycle_text + " (connections at " + join(lines) + ")",
                "mark one connection of the loop with delay=\"1\"");
    return false;
  }
  std::size_t max_level = 0;
  for (auto l : level) max_level = std::max(max_level, l);
  levels_.assign(n ? max_level + 1 : 0, {});
  for (auto i : order_) levels_[level[i]].push_back(i);
  return true;
}

std::optional<std::string> Task::prepare_replacement(std::size_t index, Component& replacement) const {
  if (index >= nodes_.size()) return "no component at index " + std::to_string(index);
  const Component& old = *nodes_[index].component;
  const auto diffs = interface_differences(old.interface_info(), replacement.interface_info(), false);
  std::vector<std::string> port_diffs;
  for (const auto& d : diffs)
    if (d.rfind("parameter", 0) != 0) port_diffs.push_back(d);
  if (!port_diffs.empty()) return "the replacement's interfaces differ: " + join(port_diffs, "; ");
  for (const auto& spec : old.interface_info().parameters)
    if (replacement.find_parameter(spec.name)) (void)replacement.set_parameter(spec.name, old.parameter(spec.name));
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
    nin->take_delay_line_from(*oin);
  }
  for (const auto& o : old.outputs()) {
    OutputBase* nout = replacement->find_output(o->name());
    if (nout->is_dynamic() && !nout->slot() && o->is_dynamic())
      static_cast<DynamicOutput*>(nout)->adopt_slot(static_cast<DynamicOutput&>(*o).release_slot());
  }
  for (const auto& e : edges_) {
    if (e.from != index) continue;
    nodes_[e.to].component->find_input(e.to_port)->retarget(replacement->find_output(e.from_port)->slot());
  }
  std::swap(node.component, replacement);
  return replacement;
}

}  // namespace agarre
