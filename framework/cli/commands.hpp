// The `agarre` subcommands; each returns the process exit code (docs/cli.md).
#pragma once

#include <string>
#include <vector>

namespace agarre::cli {

enum ExitCode : int {
  exit_ok = 0,
  exit_run_failed = 1,     // the task ran, but a component failed or would not start
  exit_usage = 2,          // bad command line
  exit_invalid_task = 3,   // the task or composite files have errors (nothing ran)
  exit_not_found = 4,      // describe: no such component type or file
  exit_unfinished = 5,     // a sequenced run ended before its sequencer reached a final state
  exit_interrupted = 130,  // SIGINT or SIGTERM (128 + SIGINT, as shells report it)
};

struct CommonOptions {
  std::vector<std::string> plugin_paths;
  std::string log_level = "info";
};

struct RunOptions {
  std::string task_file;
  std::vector<std::string> sets;
  long long cycles = -1;  // overrides the task's <run cycles>
  std::string clock;      // overrides the task's clock mode
  std::string report_file;
  // The run's output folder: ${out} in the task's parameter values, and DIR/report.json unless
  // --report names another file (empty: ${out} is out/<task name>, no report).
  std::string out_dir;
  std::vector<std::string> shows;  // --show path.port[index]: values on the progress line
  bool quiet = false;
  // Hot swap (docs/hot-swap.md): a control socket ("auto": the default folder), the console,
  // and the watch of plugin libraries and task files (poll period, s; 0: off).
  std::string control_socket;
  bool console = false;
  double watch_period_s = 0.0;
  bool allow_safety_changes = false;  // hot swap may change safety components (development only)
};

struct CtlOptions {
  std::string socket;  // empty: the only socket in the default folder
  std::vector<std::string> words;
  double timeout_s = 30.0;
};

int run_command(const CommonOptions& common, const RunOptions& opts);
int ctl_command(const CtlOptions& opts);
int validate_command(const CommonOptions& common, const std::string& task_file, const std::vector<std::string>& sets);
int plugins_command(const CommonOptions& common, bool verbose);
int describe_command(const CommonOptions& common, const std::string& what, bool markdown, const std::string& out_file);
int schema_command(const CommonOptions& common, const std::string& out_file);

}  // namespace agarre::cli
