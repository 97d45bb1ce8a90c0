// A built task's nodes and settings: what the executor, the sequencer's binding and hot swap
// read of a task, apart from how it is built (task.hpp), so that the sequencing code needs no
// part of the task's construction and the two do not include each other.
#pragma once

#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>

#include "agarre/host/flat_graph.hpp"
#include "agarre/host/plugin_host.hpp"

namespace agarre {

struct TaskNode {
  std::string path;
  std::string type;
  SourceLocation where;
  ComponentHandle component;
};

struct TaskSettings {
  std::string name;
  ClockMode clock = ClockMode::wall;
  double period_s = 0.04;
  std::size_t clock_source = 0;  // node index, lockstep only
  std::optional<std::uint64_t> cycles;
  std::optional<double> duration_s;
  unsigned threads = 1;
  ErrorPolicy on_error = ErrorPolicy::continue_run;
  // Wall time a component's step may take: a longer one fails with "overran its deadline" and
  // its outputs are dropped; a step still running past it is logged while it runs. 0: none.
  double step_deadline_s = 1.0;
  int realtime_priority = 0;  // SCHED_FIFO priority of the run's threads; 0: the normal scheduler
};

}  // namespace agarre
