// Reads task and composite (behavior) XML files with tinyxml2 into the task model,
// reporting every problem with its file and line. See docs/task-xml.md.
#pragma once

#include <cstddef>
#include <optional>
#include <string>

#include "agarre/host/task_model.hpp"

namespace agarre {

// Reads a task file and every composite file it includes (recursively). Returns the
// model even when there are errors, so that later checks can report more of them.
TaskDef load_task_file(const std::string& path, Diagnostics& diags);
// The same from text in memory; `path` names it in messages and anchors relative files.
TaskDef load_task_text(const std::string& text, const std::string& path, Diagnostics& diags);
// A task file as load_task_file reads it, or a behavior (composite) file as a task made of that
// one behavior with its exported inputs left open (TaskDef::open_inputs): what `agarre
// validate` checks against the plugins.
TaskDef load_task_or_behavior_file(const std::string& path, Diagnostics& diags);
// How many tasks deep `extends` may chain (docs/task-xml.md#extends-and-set).
inline constexpr std::size_t kMaxExtendsDepth = 8;
// Reads one composite file (and the composites it includes).
std::shared_ptr<const CompositeDef> load_composite_file(const std::string& path, Diagnostics& diags);

}  // namespace agarre
