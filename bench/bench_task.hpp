// Loads a task from XML text against the in-tree plugins, for benchmarks that need a
// ready task (they cannot use the Catch2-based tests/support helpers).
#pragma once

#include <memory>
#include <string>

#include "agarre/host/task.hpp"
#include "agarre/host/xml_loader.hpp"
#include "bench_paths.hpp"

namespace agarre::bench {

struct LoadedTask {
  std::unique_ptr<PluginHost> host;  // first: destroyed after the task it made
  Diagnostics diags;
  std::unique_ptr<Task> task;  // null when loading failed; diags says why
};

inline LoadedTask load_task(const std::string& xml, const std::string& name) {
  LoadedTask l;
  l.host = std::make_unique<PluginHost>();
  l.host->add_search_path(plugin_dir());
  const TaskDef def = load_task_text(xml, name, l.diags);
  l.host->discover(l.diags);
  l.task = Task::build(def, *l.host, {}, l.diags);
  return l;
}

}  // namespace agarre::bench
