#include "agarre/host/flat_graph.hpp"

#include <algorithm>
#include <memory>
#include <optional>
#include <set>
#include <variant>

namespace agarre {

namespace {

using PortRef = std::pair<std::size_t, std::string>;

struct Scope {
  std::string prefix;
  const GraphDef* graph = nullptr;
  std::string file;
  std::map<std::string, std::size_t> nodes;  // local id -> node index
  struct Child {
    const CompositeRef* ref = nullptr;
    std::unique_ptr<Scope> scope;
    std::size_t flat_index = 0;  // into FlatGraph::composites
  };
  std::map<std::string, Child> composites;
  std::set<std::string> unreadable;  // composites whose file the loader could not read
  // A composite's exports, resolved once when it is expanded: exported name -> node ports.
  std::map<std::string, std::vector<PortRef>> input_targets;
  std::map<std::string, std::optional<PortRef>> output_sources;
  std::vector<std::string> ids() const {
    std::vector<std::string> out;
    for (const auto& [k, v] : nodes) out.push_back(k);
    for (const auto& [k, v] : composites) out.push_back(k);
    std::sort(out.begin(), out.end());
    return out;
  }
};

// A composite's type parameter given a value: the nodes it names take that type. False when
// `name` is not a type parameter of `fc`.
bool choose_type(FlatGraph& g, const FlatComposite& fc, const std::string& name, const std::string& type,
                 const SourceLocation& where) {
  const auto it = fc.type_targets.find(name);
  if (it == fc.type_targets.end()) return false;
  for (const std::size_t node : it->second) {
    g.nodes[node].type = type;
    g.nodes[node].type_where = where;
  }
  return true;
}

class Flattener {
 public:
  Flattener(FlatGraph& g, Diagnostics& d) : g_(g), diags_(d) {}

  std::unique_ptr<Scope> expand(const GraphDef& graph, const std::string& file, const std::string& prefix, int depth,
                                const CompositeDef* def = nullptr) {
    auto scope = std::make_unique<Scope>();
    scope->prefix = prefix;
    scope->graph = &graph;
    scope->file = file;
    for (const auto& c : graph.components) {
      scope->nodes[c.id] = g_.nodes.size();
      g_.nodes.push_back({prefix + c.id, c.type, c.params, c.where, c.type_where.file.empty() ? c.where : c.type_where});
    }
    for (const auto& ref : graph.composites) {
      if (!ref.def) {  // the loader reported why; connections to it are not errors again
        scope->unreadable.insert(ref.id);
        continue;
      }
      Scope::Child child;
      child.ref = &ref;
      child.scope = expand(*ref.def, ref.def->file, prefix + ref.id + "/", depth + 1, ref.def.get());
      child.flat_index = g_.composites.size();
      g_.composites.push_back({prefix + ref.id, ref.def.get(), {}, &ref, child.scope->input_targets, {}});
      pending_.push_back({depth + 1, child.flat_index, &ref});
      scope->composites.emplace(ref.id, std::move(child));
    }
    // Exported ports and parameters are checked once per composite instance, here.
    if (def) {
      for (const auto& in : def->inputs) {
        auto& targets = scope->input_targets[in.name];
        for (const auto& t : in.targets) {
          auto more = resolve_inputs(*scope, t, in.where, "input '" + in.name + "' maps to");
          targets.insert(targets.end(), more.begin(), more.end());
        }
      }
      for (const auto& out : def->outputs)
        scope->output_sources[out.name] = resolve_output(*scope, out.source, out.where, "output '" + out.name + "' maps to");
    }
    for (const auto& c : graph.connections) {
      auto src = resolve_output(*scope, c.from, c.where);
      auto dsts = resolve_inputs(*scope, c.to, c.where);
      if (!src) {
        // Reported already; these inputs must not be reported as unconnected as well.
        g_.orphan_inputs.insert(g_.orphan_inputs.end(), dsts.begin(), dsts.end());
        continue;
      }
      for (const auto& d : dsts) g_.edges.push_back({src->first, src->second, d.first, d.second, c.delay, c.where});
    }
    return scope;
  }

  // Resolves every exported parameter of every composite to node parameters (inner
  // composites first, since outer parameters may point at inner exported ones).
  void resolve_parameters(Scope& scope) {
    for (auto& [id, child] : scope.composites) {
      resolve_parameters(*child.scope);
      auto& fc = g_.composites[child.flat_index];
      for (const auto& p : fc.def->params) {
        if (!p.type_of.empty()) {
          resolve_type_parameter(*child.scope, fc, p);
          continue;
        }
        auto& targets = fc.param_targets[p.name];
        for (const auto& t : p.targets) {
          if (auto it = child.scope->nodes.find(t.component); it != child.scope->nodes.end()) {
            targets.emplace_back(it->second, t.port);
          } else if (auto ct = child.scope->composites.find(t.component); ct != child.scope->composites.end()) {
            const auto& inner = g_.composites[ct->second.flat_index];
            auto ip = inner.param_targets.find(t.port);
            if (ip == inner.param_targets.end()) {
              diags_.error(p.where, "composite '" + t.component + "' (" + ct->second.ref->file + ") has no parameter '" + t.port + "'",
                           hint(t.port, names_of(inner.def->params), "parameters"));
            } else {
              targets.insert(targets.end(), ip->second.begin(), ip->second.end());
            }
          } else if (!child.scope->unreadable.count(t.component)) {
            diags_.error(p.where, "parameter '" + p.name + "' maps to unknown component '" + t.component + "'",
                         component_hint(*child.scope, t.component));
          }
        }
      }
    }
  }

  // Applies composite parameters, deepest composites first so that outer values win.
  void apply_composite_parameters() {
    std::stable_sort(pending_.begin(), pending_.end(), [](const Pending& a, const Pending& b) { return a.depth > b.depth; });
    for (const auto& p : pending_) {
      const auto& fc = g_.composites[p.flat_index];
      for (const auto& ep : fc.def->params)
        if (ep.default_value) assign(fc, ep.name, *ep.default_value, ep.where);
      for (const auto& a : p.ref->params) {
        if (!fc.param_targets.count(a.name) && !fc.type_targets.count(a.name)) {
          diags_.error(a.where, "composite '" + p.ref->id + "' (" + p.ref->file + ") has no parameter '" + a.name + "'",
                       hint(a.name, names_of(fc.def->params), "parameters"));
          continue;
        }
        assign(fc, a.name, a.value, a.where);
      }
    }
  }

 private:
  struct Pending {
    int depth;
    std::size_t flat_index;
    const CompositeRef* ref;
  };

  template <class T>
  static std::vector<std::string> names_of(const std::vector<T>& v) {
    std::vector<std::string> out;
    for (const auto& x : v) out.push_back(x.name);
    return out;
  }
  static std::string hint(const std::string& word, const std::vector<std::string>& names, const char* what) {
    auto h = did_you_mean(word, names);
    if (!h.empty()) return h;
    return names.empty() ? std::string("it has no ") + what : std::string(what) + ": " + join(names);
  }

  void assign(const FlatComposite& fc, const std::string& name, const std::string& value, const SourceLocation& where) {
    if (choose_type(g_, fc, name, value, where)) return;
    for (const auto& [node, param] : fc.param_targets.at(name)) g_.nodes[node].params.push_back({param, value, where});
  }

  // <param name=".." type_of="id inner.name"/>: the nodes whose type the parameter chooses.
  void resolve_type_parameter(const Scope& scope, FlatComposite& fc, const ExportedParam& p) {
    auto& targets = fc.type_targets[p.name];
    for (const auto& id : p.type_of) {
      const auto dot = id.find('.');
      const std::string local = id.substr(0, dot);
      if (auto it = scope.nodes.find(local); it != scope.nodes.end() && dot == std::string::npos) {
        targets.push_back(it->second);
      } else if (auto ct = scope.composites.find(local); ct != scope.composites.end() && dot != std::string::npos) {
        const auto& inner = g_.composites[ct->second.flat_index];
        const std::string name = id.substr(dot + 1);
        if (auto ip = inner.type_targets.find(name); ip != inner.type_targets.end()) targets.insert(targets.end(), ip->second.begin(), ip->second.end());
        else diags_.error(p.where, "composite '" + local + "' (" + ct->second.ref->file + ") has no type parameter '" + name + "'",
                          hint(name, type_parameter_names(*inner.def), "type parameters"));
      } else if (!scope.unreadable.count(local)) {
        diags_.error(p.where, "parameter '" + p.name + "' chooses the type of unknown component '" + id + "'",
                     dot == std::string::npos && scope.composites.count(local) ? "'" + local + "' is a composite: name its type parameter, " + local + ".<name>"
                                                                              : component_hint(scope, local));
      }
    }
  }
  static std::vector<std::string> type_parameter_names(const CompositeDef& def) {
    std::vector<std::string> out;
    for (const auto& p : def.params)
      if (!p.type_of.empty()) out.push_back(p.name);
    return out;
  }

  // `referrer` starts the message when ep.component is unknown ("connection names").
  std::optional<PortRef> resolve_output(Scope& scope, const Endpoint& ep, const SourceLocation& where,
                                        const std::string& referrer = "connection names") {
    if (auto it = scope.nodes.find(ep.component); it != scope.nodes.end()) return PortRef{it->second, ep.port};
    if (auto it = scope.composites.find(ep.component); it != scope.composites.end()) {
      const auto& def = *it->second.ref->def;
      const auto& sources = it->second.scope->output_sources;
      if (auto o = sources.find(ep.port); o != sources.end()) return o->second;  // errors were reported at expansion
      diags_.error(where, "composite '" + ep.component + "' (" + it->second.ref->file + ") has no output '" + ep.port + "'",
                   hint(ep.port, names_of(def.outputs), "outputs"));
      return std::nullopt;
    }
    if (!scope.unreadable.count(ep.component)) unknown_component(scope, ep, where, referrer);
    return std::nullopt;
  }

  std::vector<PortRef> resolve_inputs(Scope& scope, const Endpoint& ep, const SourceLocation& where,
                                      const std::string& referrer = "connection names") {
    if (auto it = scope.nodes.find(ep.component); it != scope.nodes.end()) return {PortRef{it->second, ep.port}};
    if (auto it = scope.composites.find(ep.component); it != scope.composites.end()) {
      const auto& def = *it->second.ref->def;
      const auto& targets = it->second.scope->input_targets;
      if (auto i = targets.find(ep.port); i != targets.end()) return i->second;  // errors were reported at expansion
      diags_.error(where, "composite '" + ep.component + "' (" + it->second.ref->file + ") has no input '" + ep.port + "'",
                   hint(ep.port, names_of(def.inputs), "inputs"));
      return {};
    }
    if (!scope.unreadable.count(ep.component)) unknown_component(scope, ep, where, referrer);
    return {};
  }

  void unknown_component(const Scope& scope, const Endpoint& ep, const SourceLocation& where, const std::string& referrer) {
    diags_.error(where, referrer + " unknown component '" + ep.component + "'", component_hint(scope, ep.component));
  }
  static std::string component_hint(const Scope& scope, const std::string& word) {
    const auto ids = scope.ids();
    auto h = did_you_mean(word, ids);
    if (h.empty()) h = ids.empty() ? "there are no components here" : "components here: " + join(ids);
    return h;
  }

  FlatGraph& g_;
  Diagnostics& diags_;
  std::vector<Pending> pending_;
};

}  // namespace

std::size_t FlatGraph::find_node(std::string_view path) const {
  for (std::size_t i = 0; i < nodes.size(); ++i)
    if (nodes[i].path == path) return i;
  return nodes.size();
}

namespace {

// Components a graph expands to, each composite file counted once (memo), saturating at
// `limit` + 1: a chain of files that each include the next twice doubles per file, and this
// count is what says so before anything is expanded.
std::size_t expanded_size(const GraphDef& graph, std::size_t limit, std::map<const GraphDef*, std::size_t>& memo) {
  if (auto it = memo.find(&graph); it != memo.end()) return it->second;
  std::size_t n = graph.components.size();
  for (const auto& ref : graph.composites) {
    if (n > limit) break;
    if (ref.def) n += expanded_size(*ref.def, limit, memo);
  }
  n = std::min(n, limit + 1);
  memo[&graph] = n;
  return n;
}

std::size_t composite_depth(const GraphDef& graph, std::map<const GraphDef*, std::size_t>& memo) {
  if (auto it = memo.find(&graph); it != memo.end()) return it->second;
  std::size_t d = 0;
  for (const auto& ref : graph.composites)
    if (ref.def) d = std::max(d, 1 + composite_depth(*ref.def, memo));
  memo[&graph] = d;
  return d;
}

// Refuses, before expanding, a task that would expand past the limits (docs/task-xml.md).
bool within_expansion_limits(const TaskDef& task, Diagnostics& diags) {
  std::map<const GraphDef*, std::size_t> sizes, depths;
  if (const std::size_t depth = composite_depth(task, depths); depth > kMaxCompositeDepth) {
    diags.error(task.where, "composites nest " + std::to_string(depth) + " levels deep, more than the limit of " +
                                std::to_string(kMaxCompositeDepth),
                "flatten the behavior files; a chain this deep is usually generated by mistake");
    return false;
  }
  const auto size = [&](const GraphDef& g) { return expanded_size(g, kMaxExpandedComponents, sizes); };
  if (size(task) <= kMaxExpandedComponents) return true;
  // Name the include that contributes most, so that the user sees where it explodes.
  const CompositeRef* worst = nullptr;
  for (const auto& ref : task.composites)
    if (ref.def && (!worst || size(*ref.def) > size(*worst->def))) worst = &ref;
  const std::string what = "the task expands to more than " + std::to_string(kMaxExpandedComponents) + " components";
  if (!worst) {
    diags.error(task.where, what);
    return false;
  }
  const std::size_t alone = size(*worst->def);
  diags.error(worst->where,
              what + " (composite '" + worst->id + "', file " + worst->file + ", alone expands to " +
                  (alone > kMaxExpandedComponents ? std::string("more than the limit") : std::to_string(alone)) + ")",
              "a composite included several times by files that are themselves included several times multiplies; include it once and share its outputs");
  return false;
}

std::string port_text(const FlatGraph& g, std::size_t node, const std::string& port) { return g.nodes[node].path + "." + port; }

// <splice>: the consumers of `output` read `through.out_port`, which reads `output`.
void apply_splices(FlatGraph& g, const TaskDef& task, Diagnostics& diags) {
  for (const auto& sp : task.splices) {
    const std::size_t from = g.find_node(sp.output.component);
    if (from == g.nodes.size()) {
      std::vector<std::string> paths;
      for (const auto& n : g.nodes) paths.push_back(n.path);
      const bool composite = std::any_of(g.composites.begin(), g.composites.end(), [&](const FlatComposite& c) { return c.path == sp.output.component; });
      diags.error(sp.where, "splice: no component named '" + sp.output.component + "' in this task",
                  composite ? "'" + sp.output.component + "' is a composite: name the inner component whose output it shows (e.g. " +
                                  sp.output.component + "/<id>." + sp.output.port + ")"
                            : did_you_mean(sp.output.component, paths));
      continue;
    }
    const std::size_t through = g.find_node(sp.through);
    if (through == g.nodes.size() || sp.through.find('/') != std::string::npos) {
      diags.error(sp.where, "splice: 'through' names no component of the task itself: '" + sp.through + "'",
                  "declare <component id=\"" + sp.through + "\" type=\"...\"/> in this task file");
      continue;
    }
    if (through == from) {
      diags.error(sp.where, "splice: '" + sp.through + "' cannot be spliced into its own output");
      continue;
    }
    std::size_t moved = 0;
    for (auto& e : g.edges) {
      if (e.from != from || e.from_port != sp.output.port || e.to == through) continue;
      e.from = through;
      e.from_port = sp.out_port;
      ++moved;
    }
    if (moved == 0) {
      diags.error(sp.where, "splice: output " + port_text(g, from, sp.output.port) + " feeds no connection",
                  "splice into an output some component reads");
      continue;
    }
    g.edges.push_back({from, sp.output.port, through, sp.in_port, 0, sp.where});
  }
}

}  // namespace

FlatGraph flatten(const TaskDef& task, Diagnostics& diags) {
  FlatGraph g;
  if (!within_expansion_limits(task, diags)) return g;
  Flattener f(g, diags);
  auto root = f.expand(task, task.file, "", 0);
  f.resolve_parameters(*root);
  f.apply_composite_parameters();
  apply_splices(g, task, diags);
  apply_parameter_sets(g, task.param_sets, diags);
  return g;
}

std::variant<ParamOverride, std::string> parse_override(std::string_view text) {
  const auto eq = text.find('=');
  if (eq == std::string_view::npos) return "expected 'component.parameter=value', got '" + std::string(text) + "'";
  const std::string target(text.substr(0, eq));
  const auto dot = target.rfind('.');
  if (dot == std::string::npos || dot == 0 || dot + 1 == target.size())
    return "expected 'component.parameter=value', got '" + std::string(text) + "'";
  return ParamOverride{target, std::string(text.substr(eq + 1))};
}

namespace {

// One "path.param=value", from --set or a <set param> line: on the node of that path, or on the
// nodes an exported parameter of the composite of that path sets.
void apply_parameter(FlatGraph& g, const std::string& path, const std::string& param, const std::string& value,
                     const SourceLocation& where, Diagnostics& diags) {
  if (const auto n = g.find_node(path); n < g.nodes.size()) {
    g.nodes[n].params.push_back({param, value, where});
    return;
  }
  auto fc = std::find_if(g.composites.begin(), g.composites.end(), [&](const FlatComposite& c) { return c.path == path; });
  if (fc != g.composites.end()) {
    if (choose_type(g, *fc, param, value, where)) return;
    auto it = fc->param_targets.find(param);
    if (it == fc->param_targets.end()) {
      std::vector<std::string> names;
      for (const auto& p : fc->def->params) names.push_back(p.name);
      auto hint = did_you_mean(param, names);
      if (hint.empty()) hint = names.empty() ? "it has no parameters" : "parameters: " + join(names);
      diags.error(where, "composite '" + path + "' has no parameter '" + param + "'", hint);
      return;
    }
    for (const auto& [node, p] : it->second) g.nodes[node].params.push_back({p, value, where});
    return;
  }
  std::vector<std::string> paths;
  for (const auto& n : g.nodes) paths.push_back(n.path);
  for (const auto& c : g.composites) paths.push_back(c.path);
  diags.error(where, "no component or composite named '" + path + "'", did_you_mean(path, paths));
}

}  // namespace

void apply_overrides(FlatGraph& g, const std::vector<ParamOverride>& overrides, Diagnostics& diags) {
  for (const auto& o : overrides) {
    const auto dot = o.target.rfind('.');
    apply_parameter(g, o.target.substr(0, dot), o.target.substr(dot + 1), o.value, {"--set " + o.target + "=" + o.value, 0}, diags);
  }
}

void apply_parameter_sets(FlatGraph& g, const std::vector<ParamSetDecl>& sets, Diagnostics& diags) {
  for (const auto& s : sets) apply_parameter(g, s.path, s.param, s.value, s.where, diags);
}

}  // namespace agarre
