// Helpers shared by the tests: load a task from XML text or a file against the in-tree
// plugins, and look at the diagnostics.
#pragma once

#include <memory>
#include <string>

#include "agarre/host/executor.hpp"
#include "agarre/host/task.hpp"
#include "agarre/host/xml_loader.hpp"

namespace agarre::test {

// Folder holding the in-tree plugin libraries of this build.
std::string plugin_dir();
// The source tree root (for behaviors/ and tasks/).
std::string source_dir();
// A fresh folder for files a test writes, removed and re-created on each call.
std::string scratch_dir(const std::string& name);

struct Loaded {
  std::unique_ptr<PluginHost> host;  // declared first: destroyed after the task
  Diagnostics diags;
  std::unique_ptr<Task> task;
  std::string errors() const { return diags.str(); }
};

// Loads a task from text; `path` names it in messages and anchors relative composite files.
Loaded load_text(const std::string& xml, const std::string& path = "inline.xml",
                 const std::vector<ParamOverride>& overrides = {});
Loaded load_file(const std::string& path, const std::vector<ParamOverride>& overrides = {});
// Writes `text` to `path` (creating folders); returns `path`.
std::string write_file(const std::string& path, const std::string& text);

}  // namespace agarre::test
