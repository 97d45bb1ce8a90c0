// agarre: run, validate and inspect tasks and plugins.
#include <unistd.h>

#include <cerrno>
#include <cstring>

#include <CLI/CLI.hpp>
#include <boost/dll/runtime_symbol_info.hpp>
#include <filesystem>
#include <string>
#include <vector>

#include "agarre/config.hpp"
#include "commands.hpp"
#include "option_checks.hpp"

namespace {

// `agarre landmark ...` runs the control package's `agarre-landmark` tool from beside this
// executable (git-style), so that the framework's command does not depend on the package;
// `agarre report ...` runs the mission package's `agarre-mission-report` the same way.
int forward_to_tool(const char* tool, const char* package, int argc, char** argv) {
  const auto path = std::filesystem::path(boost::dll::program_location().parent_path().string()) / tool;
  std::vector<char*> args{const_cast<char*>(path.c_str())};
  for (int i = 2; i < argc; ++i) args.push_back(argv[i]);
  args.push_back(nullptr);
  ::execv(path.c_str(), args.data());
  std::fprintf(stderr, "agarre %s: cannot run '%s' (%s); it comes with the %s\n", argv[1], path.c_str(), std::strerror(errno),
               package);
  return agarre::cli::exit_usage;
}

}  // namespace

int main(int argc, char** argv) {
  using namespace agarre::cli;
  if (argc > 1 && std::string(argv[1]) == "landmark")
    return forward_to_tool("agarre-landmark", "control package (-DAGARRE_WITH_CONTROL=ON)", argc, argv);
  if (argc > 1 && std::string(argv[1]) == "report")
    return forward_to_tool("agarre-mission-report", "mission package (the simulator, grasp, tracking and control packages)", argc, argv);
  CLI::App app{"agarre: behavior-based robot control tasks for visual grasp execution"};
  app.require_subcommand(1);
  app.set_version_flag("--version", std::string(AGARRE_VERSION_STRING));
  CommonOptions common;
  app.add_option("--plugin-path", common.plugin_paths, "Extra plugin folder (repeatable); also AGARRE_PLUGIN_PATH");
  app.add_option("--log-level", common.log_level, "trace, debug, info, warn, error")
      ->check(CLI::IsMember({"trace", "debug", "info", "warn", "error", "off"}));

  RunOptions run;
  auto* run_cmd = app.add_subcommand("run", "Load, check and run a task");
  run_cmd->add_option("task", run.task_file, "Task XML file")->required();
  run_cmd->add_option("--set", run.sets, "Override a parameter: component.param=value (repeatable)");
  run_cmd->add_option("--cycles", run.cycles, "Run this many cycles (overrides <run cycles>)")->check(agarre::cli::whole_number(0, "cycles"));
  run_cmd->add_option("--clock", run.clock, "Override the clock mode")->check(CLI::IsMember({"wall", "free"}));
  run_cmd->add_option("--report", run.report_file, "Write a JSON run report here");
  run_cmd->add_option("--out", run.out_dir,
                      "Output folder: ${out} in the task's parameter values (default out/<task name>); report in DIR/report.json");
  run_cmd->add_option("--show", run.shows, "Add a component output to the progress line: path.port or path.port[index] (repeatable)");
  run_cmd->add_flag("-q,--quiet", run.quiet, "No progress lines");
  run_cmd->add_option("--control", run.control_socket,
                      "Serve control commands on this Unix socket ('auto': <runtime folder>/<task>-<pid>.sock)");
  run_cmd->add_flag("--console", run.console, "Read control commands from standard input");
  run_cmd->add_flag("--allow-safety-changes", run.allow_safety_changes,
                    "Let hot swap change safety components (the guard) while the task runs: for development only");
  bool watch = false;
  double watch_period_s = 0.5;
  run_cmd->add_flag("--watch", watch, "Reload rebuilt plugin libraries and apply task-file changes while running");
  run_cmd->add_option("--watch-period", watch_period_s, "Seconds between two looks at the watched files (0.5)")
      ->check(agarre::cli::finite_between(0.01, 60.0, "seconds"));

  CtlOptions ctl;
  auto* ctl_cmd = app.add_subcommand("ctl", "Send a control command to a running task (swap, set, reload, apply, status, log, stop)");
  ctl_cmd->add_option("--socket", ctl.socket, "The run's control socket (default: the only one in the default folder)");
  ctl_cmd->add_option("--timeout", ctl.timeout_s, "Seconds to wait for the reply")->check(agarre::cli::finite_between(0.1, 3600.0, "seconds"));
  ctl_cmd->add_option("command", ctl.words, "The command and its arguments")->required();

  std::string validate_file;
  std::vector<std::string> validate_sets;
  auto* validate_cmd = app.add_subcommand("validate", "Check a task (and its composites), or a behavior file, without running it");
  validate_cmd->add_option("task", validate_file, "Task or behavior XML file")->required();
  validate_cmd->add_option("--set", validate_sets, "Override a parameter: component.param=value (repeatable)");

  bool verbose = false;
  auto* plugins_cmd = app.add_subcommand("plugins", "List the component types on the plugin search path");
  plugins_cmd->add_flag("-v,--verbose", verbose, "Also list libraries that failed to load, and why");

  std::string what, out_file;
  bool markdown = false;
  auto* describe_cmd = app.add_subcommand("describe", "Print a component type's (or composite file's) interfaces");
  describe_cmd->add_option("type", what, "Component type name, or a composite/behavior XML file");
  describe_cmd->add_flag("--markdown", markdown, "Print the Markdown reference of every component type");
  describe_cmd->add_option("-o,--output", out_file, "Write to this file instead of standard output");

  // Listed for --help; handled by forward_to_tool() before parsing.
  app.add_subcommand("landmark", "Learn the landmark segment from a stereo pair of a template (agarre-landmark)")
      ->allow_extras();
  app.add_subcommand("report", "Plots and an HTML page of a mission run folder (agarre-mission-report DIR)")->allow_extras();

  std::string schema_out;
  auto* schema_cmd = app.add_subcommand("schema", "Write an XSD of task files for editor completion");
  schema_cmd->add_option("-o,--output", schema_out, "Write to this file instead of standard output");

  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    const int code = app.exit(e);
    return code == 0 ? exit_ok : exit_usage;
  }
  if (*run_cmd) {
    if (watch) run.watch_period_s = watch_period_s;
    return run_command(common, run);
  }
  if (*ctl_cmd) return ctl_command(ctl);
  if (*validate_cmd) return validate_command(common, validate_file, validate_sets);
  if (*plugins_cmd) return plugins_command(common, verbose);
  if (*describe_cmd) {
    if (what.empty() && !markdown) {
      std::fprintf(stderr, "describe: name a component type or a composite file, or pass --markdown\n");
      return exit_usage;
    }
    return describe_command(common, what, markdown, out_file);
  }
  if (*schema_cmd) return schema_command(common, schema_out);
  return exit_usage;
}
