// Hot swap of component implementations while a task runs (thesis §3.1.1: "each component can
// be replaced by another one with the same definition of each of their interfaces"; docs/hot-swap.md).
//
// Requests arrive as command lines from any thread (the control socket, the console, tests)
// and are applied by the run loop between two cycles, in order. A request either takes effect
// completely or not at all: every replacement is made, configured and checked before the
// first one is committed, and when anything fails the old instances keep running and the
// reply says why. Every request is logged with its time, the cycle and the result.
//
//   swap <component> <type>            another implementation (parameters carried by name)
//   set <component> <param> <value>    a parameter: a new instance of the same type
//   reload <library>                   a rebuilt plugin library: every component it made
//   apply                              the task file (and its composites) as they are now
//   status | log | help | stop
#pragma once

#include <chrono>
#include <cstdint>
#include <filesystem>
#include <future>
#include <memory>
#include <mutex>
#include <string>
#include <vector>

#include "agarre/host/executor.hpp"
#include "agarre/host/flat_graph.hpp"

namespace agarre {

struct SwapRecord {
  std::chrono::system_clock::time_point when;  // when it was applied
  std::uint64_t cycle = 0;                     // the first cycle that runs with it
  double task_time_s = 0.0;
  std::string source;   // "control", "console", "watch", "api"
  std::string request;  // the command line
  bool ok = false;
  std::string result;   // the reply: what changed, or why nothing did
  double latency_s = 0.0;  // from submission to applied (the next cycle runs the new code)
};

struct HotSwapOptions {
  // The task file and the --set overrides it was loaded with, for `apply` and the watch.
  std::string task_file;
  std::vector<ParamOverride> overrides;
  // Poll the plugin libraries in use and the task's files this often, and apply what changed
  // (a rebuilt library is reloaded, a changed file is applied). Zero: no watch.
  double watch_period_s = 0.0;
  // Let live changes reach safety components (development only: agarre run --allow-safety-changes).
  bool allow_safety_changes = false;
};

class FileWatch;

// A reply as it is printed: one line per entry (kEntrySeparator), entries after the first indented.
std::string reply_as_lines(std::string reply);

class HotSwap {
 public:
  HotSwap(Task& task, Executor& executor, PluginHost& host, HotSwapOptions options = {});
  ~HotSwap();
  HotSwap(const HotSwap&) = delete;
  HotSwap& operator=(const HotSwap&) = delete;

  // Any thread: queues a command; the future gets its one-line reply ("ok: ..." or
  // "error: ..."), once the run loop has applied it.
  std::future<std::string> submit(std::string command, std::string source = "api");

  // After the run: answers the queued requests and every later one with an error (the
  // control thread and the console may outlive the run loop).
  void close();

  // The run loop, between two cycles: applies the queued commands, then (when watching and
  // the poll period has passed) what changed on disk.
  void apply_pending();

  // Applied requests, oldest first (the last kMaxRecords).
  std::vector<SwapRecord> records() const;
  static constexpr std::size_t kMaxRecords = 10000;
  // A reply is one line on the control socket; a reply of several entries (`log`) separates them
  // with this, and `agarre ctl` and the console print one entry per line (reply_as_lines).
  static constexpr char kEntrySeparator = '\t';

 private:
  struct Pending {
    std::string command;
    std::string source;
    std::chrono::steady_clock::time_point submitted;
    std::promise<std::string> reply;
  };

  std::string execute(const std::string& command, bool& ok);
  std::string swap_type(const std::vector<std::string>& words, bool& ok);
  std::string set_parameter(const std::vector<std::string>& words, bool& ok);
  // Why node `node` may not change while the task runs (a safety component), or empty.
  std::string safety_refusal(std::size_t node) const;
  std::string reload_library(const std::string& library, bool& ok);
  std::string apply_task_file(bool& ok);
  std::string status() const;
  std::string log_text() const;
  void poll_watch();
  void record(const std::string& source, const std::string& request, bool ok, const std::string& result,
              std::chrono::steady_clock::time_point submitted);
  // The libraries the running components come from, and the task's files.
  void refresh_watch_list();

  Task& task_;
  Executor& executor_;
  PluginHost& host_;
  HotSwapOptions options_;
  FlatGraph current_;  // the task as last loaded from its file (for `apply`)
  bool have_current_ = false;

  mutable std::mutex mutex_;  // guards queue_ and records_
  std::vector<std::unique_ptr<Pending>> queue_;
  std::vector<SwapRecord> records_;
  bool closed_ = false;

  std::unique_ptr<FileWatch> watch_;
  std::chrono::steady_clock::time_point next_poll_;
};

}  // namespace agarre
