// The JSON report of a run, read back (issue 8, "what a run leaves"): what `agarre run --report`
// (or --out) writes (docs/cli.md): the task, its cycles and times, the signals, the failures and,
// with a sequencer, the mission's outcome, reason and history of states (docs/mission.md).
#pragma once

#include <optional>
#include <string>
#include <string_view>
#include <variant>
#include <vector>

namespace agarre::mission {

struct StateVisit {
  std::string state;
  long long entered_cycle = 0;
  double entered_time_s = 0.0;
  // When the state was left: how and where to.
  bool left = false;
  long long left_cycle = 0;
  double left_time_s = 0.0;
  std::string event, signal, component, detail, to;
};

struct ReportSignal {
  std::string component, name, detail;
  long long cycle = 0;
  double time_s = 0.0;
};

struct ReportFailure {
  std::string component, what;
  long long cycle = 0;
};

struct RunReport {
  std::string file;  // the report file read
  std::string task, task_file, stop_reason;
  long long cycles = 0;
  double task_time_s = 0.0, wall_time_s = 0.0;
  std::vector<ReportSignal> signals;
  std::vector<ReportFailure> failures;
  // The sequencer's part; `outcome` is "unfinished" without one.
  bool has_sequencer = false;
  std::string sequencer_name, sequencer_type, outcome = "unfinished", reason, final_state;
  std::vector<StateVisit> history;
};

// The report, or a sentence naming the file and the line (syntax) or the key (content) at fault.
std::variant<RunReport, std::string> parse_run_report(std::string_view text, const std::string& file);
std::variant<RunReport, std::string> read_run_report(const std::string& file);

// The first visit of `state` in the history, or null.
const StateVisit* first_visit(const RunReport& report, std::string_view state);

}  // namespace agarre::mission
