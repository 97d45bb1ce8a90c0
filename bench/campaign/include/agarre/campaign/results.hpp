// What the grasp campaign makes of its missions' run reports (docs/mission.md, `--report`): the
// outcome and the reason from the sequencer, the state the mission failed in; the success rate
// with a 95 % Wilson score interval per method and object and per method overall, the failure
// reasons counted, and the time per mission; written as CSV, JSON and a Markdown summary.
#pragma once

#include <map>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "agarre/campaign/plan.hpp"

namespace agarre::campaign {

struct MissionResult {
  Mission mission;
  std::string outcome;       // succeeded, failed, unfinished; timeout or error when no report came
  std::string reason;        // the sequencer's reason (or why there is no report)
  std::string failed_state;  // the state the mission left for safe_stop (empty on success)
  std::string cause;         // every signal that sent the mission into a recovery or the safe stop: "event: detail; ..."
  double sim_time_s = 0.0;   // task time
  double wall_time_s = 0.0;  // as measured by the campaign
  int exit_code = 0;
};

// From a run report (agarre run --report); the mission and wall time are the caller's.
void read_report(const nlohmann::json& report, MissionResult& out);

// The reason without the detail the host appends (" (<component>: ...)"), to count alike
// failures together: "'slipped' in lift_verify after 2 recoveries (max_retries = 2) (mission/
// halt: ...)" gives "'slipped' in lift_verify after 2 recoveries (max_retries = 2)".
std::string reason_key(const std::string& reason);

struct Interval {
  double low = 0.0;
  double high = 1.0;
};
// Wilson score interval of a binomial proportion; z = 1.96 for 95 %. [0, 1] when n = 0.
Interval wilson(int successes, int n, double z = 1.959963984540054);

struct Tally {
  std::string method;
  std::string object;  // "all" for a method's overall tally
  int missions = 0;
  int successes = 0;
  Interval interval;
  std::map<std::string, int> failures;  // reason_key -> count
  double median_wall_s = 0.0;
  double median_sim_s = 0.0;
};

struct Summary {
  std::vector<Tally> per_object;  // method by method (in the campaign's order), objects in order
  std::vector<Tally> overall;     // one per method
};

Summary summarize(const std::vector<MissionResult>& results, const std::vector<std::string>& methods);

std::string results_csv(const std::vector<MissionResult>& results);
nlohmann::json results_json(const std::vector<MissionResult>& results, const Summary& summary);
// A Markdown table per object (one column group per method) and the overall rates and reasons.
std::string summary_markdown(const Summary& summary, const std::vector<std::string>& methods);

double median(std::vector<double> values);

}  // namespace agarre::campaign
