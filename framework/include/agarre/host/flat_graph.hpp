// A task with every composite expanded: nodes named by path ("approach/law") and edges
// between node ports. Composites vanish here; their exported ports and parameters are
// resolved to the inner components they stand for (thesis §3.1.1: a chain of filters is
// a higher-level filter).
#pragma once

#include <map>
#include <variant>
#include <string>
#include <vector>

#include "agarre/host/task_model.hpp"

namespace agarre {

struct FlatNode {
  std::string path;  // "id" at task level, "composite/id" inside composites
  std::string type;
  std::vector<ParamAssignment> params;  // in order of application: later ones win
  SourceLocation where;
  SourceLocation type_where;  // where the type was chosen (the declaration, or a <set>)
};

struct FlatEdge {
  std::size_t from = 0;
  std::string from_port;
  std::size_t to = 0;
  std::string to_port;
  unsigned delay = 0;
  SourceLocation where;
};

struct FlatComposite {
  std::string path;
  const CompositeDef* def = nullptr;
  // exported parameter -> the node parameters it sets
  std::map<std::string, std::vector<std::pair<std::size_t, std::string>>> param_targets;
  const CompositeRef* ref = nullptr;  // the element that includes it (file as written, line)
  // exported input -> the node inputs it feeds
  std::map<std::string, std::vector<std::pair<std::size_t, std::string>>> input_targets;
  // exported type parameter (type_of) -> the nodes whose type it chooses
  std::map<std::string, std::vector<std::size_t>> type_targets;
};

struct FlatGraph {
  std::vector<FlatNode> nodes;
  std::vector<FlatEdge> edges;
  std::vector<FlatComposite> composites;
  // Inputs named by a connection whose source was not found (already reported), so that
  // they are not reported as unconnected too.
  std::vector<std::pair<std::size_t, std::string>> orphan_inputs;
  std::size_t find_node(std::string_view path) const;  // nodes.size() when absent
};

// Limits checked before a task is expanded (docs/task-xml.md#limits): a few small files that
// each include the next twice would otherwise expand to millions of components.
inline constexpr std::size_t kMaxExpandedComponents = 20000;
inline constexpr std::size_t kMaxCompositeDepth = 32;

// Expands every composite, then applies the task's <splice> elements and its <set param> lines.
FlatGraph flatten(const TaskDef& task, Diagnostics& diags);

// "--set path.param=value": `path` is a node path or a composite path (exported parameter).
struct ParamOverride {
  std::string target;  // "path.param"
  std::string value;
};
// Parses "path.param=value"; returns an error message on bad syntax.
std::variant<ParamOverride, std::string> parse_override(std::string_view text);
// Appends the overrides to the nodes they name; unknown names become errors.
void apply_overrides(FlatGraph& g, const std::vector<ParamOverride>& overrides, Diagnostics& diags);
// The same for a task's <set param> lines, each reported at its file and line (flatten calls it).
void apply_parameter_sets(FlatGraph& g, const std::vector<ParamSetDecl>& sets, Diagnostics& diags);

}  // namespace agarre
