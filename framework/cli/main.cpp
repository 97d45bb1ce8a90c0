// agarre: run, validate and inspect tasks and plugins.
#include <CLI/CLI.hpp>
#include <cstdio>
#include <boost/dll/runtime_symbol_info.hpp>
#include <filesystem>
#include <string>
#include <vector>

#include "agarre/config.hpp"
#include "commands.hpp"
#include "external_commands.hpp"
#include "option_checks.hpp"

int main(int argc, char** argv) {
  using namespace agarre::cli;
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

  std::string schema_out;
  auto* schema_cmd = app.add_subcommand("schema", "Write an XSD of task files for editor completion");
  schema_cmd->add_option("-o,--output", schema_out, "Write to this file instead of standard output");

  // Any other first word is a command of its own, agarre-NAME (external_commands.hpp); those
  // beside this executable are listed in --help.
  const std::filesystem::path self_dir = boost::dll::program_location().parent_path().string();
  if (argc > 1 && argv[1][0] != '-') {
    bool built_in = false;
    for (const CLI::App* sub : app.get_subcommands([](CLI::App*) { return true; })) built_in |= sub->get_name() == argv[1];
    if (!built_in) return run_external_command(self_dir, argc, argv);
  }
  for (const auto& [name, path] : external_commands(self_dir))
    app.add_subcommand(name, "runs " + path.filename().string() + " (agarre " + name + " --help for its options)")->allow_extras();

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
