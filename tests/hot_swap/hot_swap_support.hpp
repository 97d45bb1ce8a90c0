// Shared by the hot-swap tests: a task run cycle by cycle in process with a HotSwap between
// cycles (as `agarre run` does in its on_cycle callback), the swap fixture's variants, and
// what the process has mapped.
#pragma once

#include <chrono>
#include <filesystem>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "agarre/host/executor.hpp"
#include "agarre/host/hot_swap.hpp"
#include "agarre/host/plugin_host.hpp"
#include "agarre/host/task.hpp"
#include "test_support.hpp"

namespace agarre::hot_swap_test {

// The in-tree demo plugin library.
std::filesystem::path demo_library();
// The swap fixture built as `variant` (1..5; see swap_fixture.cpp): <dir>/v<variant>/swap_fixture.so.
std::filesystem::path fixture_variant(int variant);
// Puts the fixture `variant` at `destination` as a build would: a temporary file, then a rename.
void install_variant(int variant, const std::filesystem::path& destination);
// Replaces `destination` by `text` the same way.
void write_atomically(const std::filesystem::path& destination, const std::string& text);

struct RigOptions {
  std::vector<std::filesystem::path> search_paths;  // besides the in-tree plugin folder
  std::vector<std::filesystem::path> libraries;     // loaded before the task is built (default: demo)
  bool discover = false;                            // load every library on the search path instead
  std::string task_file;                            // for `apply` and the watch of task files
  std::string task_path = "inline.xml";             // names the XML text in messages
  double watch_period_s = 0.0;
  bool allow_safety_changes = false;
};

// A task built from XML text or a file, its executor (started) and the hot swap.
class Rig {
 public:
  // From XML text (empty: from options.task_file).
  Rig(const std::string& xml, RigOptions options = {});
  ~Rig();

  // One cycle at the next task time, then the hot swap's turn (queued requests, the watch).
  void cycle();
  // Submits `command`, lets the run loop apply it between two cycles and returns the reply.
  std::string command(const std::string& command);
  // Cycles (sleeping `pause` between them) until `done` or `timeout`; false on timeout.
  bool cycle_until(const std::function<bool()>& done, std::chrono::milliseconds timeout,
                   std::chrono::milliseconds pause = std::chrono::milliseconds(10));

  // Output values this cycle (see agarre::test::output_value); NaN when absent.
  double value(std::string_view path, std::string_view port) const;
  template <PortType T>
  const T* output(std::string_view path, std::string_view port) const {
    return agarre::test::output_value<T>(*task_, path, port);
  }
  const Component* component(std::string_view path) const;
  std::string type_of(std::string_view path) const;

  PluginHost& host() { return *host_; }
  Task& task() { return *task_; }
  Executor& executor() { return *executor_; }
  HotSwap& swap() { return *swap_; }
  double time_s() const { return time_s_; }

 private:
  std::unique_ptr<PluginHost> host_;  // first: destroyed after everything it made
  std::unique_ptr<Task> task_;
  std::unique_ptr<Executor> executor_;
  std::unique_ptr<HotSwap> swap_;
  double time_s_ = 0.0;
};

// Process memory and mappings, from /proc/self.
std::size_t resident_bytes();
// Distinct mapped files (device and inode) whose path contains `name`.
std::size_t mapped_files(const std::string& name);

}  // namespace agarre::hot_swap_test
