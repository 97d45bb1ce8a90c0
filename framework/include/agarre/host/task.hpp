// A loaded task: every component instantiated, parameterised, configured and connected,
// with connections type-checked and the execution order fixed — all before the first
// cycle. Building reports every problem at once.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "agarre/host/flat_graph.hpp"
#include "agarre/host/plugin_host.hpp"
#include "agarre/host/task_node.hpp"

namespace agarre {

struct SequencerBinding;

class Task {
 public:
  // Loads the plugins the task names, then instantiates and checks everything.
  // Returns null when there were errors (all of them are in `diags`).
  static std::unique_ptr<Task> from_file(const std::string& path, PluginHost& host,
                                         const std::vector<ParamOverride>& overrides, Diagnostics& diags);
  // The same for a loaded definition (load_task_or_behavior_file, for agarre validate).
  static std::unique_ptr<Task> from_definition(const TaskDef& def, PluginHost& host,
                                               const std::vector<ParamOverride>& overrides, Diagnostics& diags);
  static std::unique_ptr<Task> build(const TaskDef& def, PluginHost& host, const std::vector<ParamOverride>& overrides,
                                     Diagnostics& diags);
  // Builds from components made in code (tests, benchmarks): nodes are given, edges by path.
  static std::unique_ptr<Task> assemble(std::vector<TaskNode> nodes, std::vector<FlatEdge> edges,
                                        TaskSettings settings, Diagnostics& diags);

  const std::vector<TaskNode>& nodes() const { return nodes_; }
  const std::vector<FlatEdge>& edges() const { return edges_; }
  const TaskSettings& settings() const { return settings_; }
  TaskSettings& settings() { return settings_; }
  // Topological order (ties broken by declaration order) and parallel levels.
  const std::vector<std::size_t>& order() const { return order_; }
  const std::vector<std::vector<std::size_t>>& levels() const { return levels_; }
  std::size_t find(std::string_view path) const;  // nodes().size() when absent
  // The <sequencer> of the task (sequencing.hpp), or null.
  const SequencerBinding* sequencer() const { return sequencer_.get(); }
  void set_sequencer(std::shared_ptr<SequencerBinding> s) { sequencer_ = std::move(s); }

  // Hot-swap seam, in two steps so that nothing changes until the replacement is known good:
  // prepare checks interfaces, carries parameters over by name and configures it;
  // commit rewires both sides and returns the old component. Call between cycles only.
  // Parameters: with `carry_parameters`, the old instance's values are set on the replacement
  // by name, except those named in `keep` (already set on it); the names that did not fit (the
  // replacement has no such parameter, or refuses the value) are appended to `not_carried`.
  struct ReplacementOptions {
    bool carry_parameters = true;
    std::vector<std::string> keep;
    // Executor::replace: the caller has already prepared (and configured) the replacement.
    bool prepared = false;
  };
  std::optional<std::string> prepare_replacement(std::size_t index, Component& replacement,
                                                 const ReplacementOptions& options,
                                                 std::vector<std::string>* not_carried = nullptr) const;
  std::optional<std::string> prepare_replacement(std::size_t index, Component& replacement) const {
    return prepare_replacement(index, replacement, ReplacementOptions{});
  }
  ComponentHandle commit_replacement(std::size_t index, ComponentHandle replacement);
  // After a replacement by another type: the node's type as reported from then on.
  void set_node_type(std::size_t index, std::string type) { nodes_.at(index).type = std::move(type); }

 private:
  Task() = default;
  // `flat`, when the task comes from XML, lets errors name composites and connections as written.
  // `open_inputs`: exported inputs of composites may stay unconnected (TaskDef::open_inputs).
  bool wire(Diagnostics& diags, const FlatGraph* flat = nullptr, bool open_inputs = false);
  void resolve_following_outputs();
  bool schedule(Diagnostics& diags);
  void report_cycles(Diagnostics& diags) const;

  std::vector<TaskNode> nodes_;
  std::vector<FlatEdge> edges_;
  TaskSettings settings_;
  std::vector<std::size_t> order_;
  std::vector<std::vector<std::size_t>> levels_;
  std::shared_ptr<SequencerBinding> sequencer_;  // shared_ptr: the type may stay incomplete here
};

}  // namespace agarre
