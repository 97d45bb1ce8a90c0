// Helpers shared by the tests: load a task from XML text or a file against the in-tree
// plugins, and look at the diagnostics.
#pragma once

#include <cstdint>
#include <memory>
#include <optional>
#include <stdexcept>
#include <string_view>
#include <string>

#include "agarre/host/executor.hpp"
#include "agarre/host/task.hpp"
#include "agarre/host/xml_loader.hpp"

namespace agarre::test {

// Paths of this clone and build. Only test_support.cpp has them as compile definitions; other
// test sources call these (tests/CMakeLists.txt, cmake/AgarrePathDefinitions.cmake).
// Folder holding the in-tree plugin libraries of this build.
std::string plugin_dir();
// The source tree root (for behaviors/ and tasks/).
std::string source_dir();
// The tests' folder of the build tree (<build>/tests), for files a test writes and keeps.
std::string test_binary_dir();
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
// The value of the double parameter `name` of the component at `path` of a loaded task.
double double_parameter(const Loaded& l, const std::string& path, const std::string& name);
// The value on output `port` of the component at `path` this cycle; null when absent.
// Throws std::logic_error when there is no such port or its type is not T (a test mistake).
template <PortType T>
const T* output_value(const Task& task, std::string_view path, std::string_view port) {
  const std::size_t i = task.find(path);
  if (i == task.nodes().size()) throw std::logic_error("no component '" + std::string(path) + "'");
  OutputBase* out = task.nodes()[i].component->find_output(port);
  if (!out) throw std::logic_error("'" + std::string(path) + "' has no output '" + std::string(port) + "'");
  if (!(out->type() == type_tag<T>()))
    throw std::logic_error("output '" + std::string(port) + "' is " + out->type().str() + ", not " + type_tag<T>().str());
  // The type tag matched, so the output is an Output<T> (no dynamic_cast across libraries).
  const auto* typed = static_cast<const Output<T>*>(out);
  return typed->present() ? &typed->last() : nullptr;
}

// Loads tasks/<file> of the source tree with the overrides, runs it to its end (or for `cycles`
// cycles) and returns the report; a task that does not load fails the test with its errors.
RunResult run_source_task(const std::string& file, const std::vector<ParamOverride>& overrides,
                          std::optional<std::uint64_t> cycles = std::nullopt);
// The entries of an index such as a frame writer's times.txt: lines neither empty nor comments.
std::size_t index_entries(const std::string& path);

// Writes `text` to `path` (creating folders); returns `path`.
std::string write_file(const std::string& path, const std::string& text);

}  // namespace agarre::test
