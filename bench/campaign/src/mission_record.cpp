// A mission's result from its report and the campaign's record of its process (mission_record.hpp).
#include "agarre/campaign/mission_record.hpp"

#include <fstream>

#include "agarre/text/atomic_write.hpp"

namespace agarre::campaign {

nlohmann::json job_outcome_json(const JobOutcome& outcome) {
  return {{"exit_code", outcome.exit_code}, {"timed_out", outcome.timed_out}, {"wall_s", outcome.wall_s}, {"error", outcome.error}};
}

JobOutcome job_outcome_from_json(const nlohmann::json& record) {
  JobOutcome outcome;
  outcome.exit_code = record.at("exit_code").get<int>();
  outcome.timed_out = record.at("timed_out").get<bool>();
  outcome.wall_s = record.at("wall_s").get<double>();
  outcome.error = record.value("error", std::string());
  return outcome;
}

bool write_job_outcome(const std::filesystem::path& file, const JobOutcome& outcome) {
  return text::write_file_atomically(file, job_outcome_json(outcome).dump(2) + "\n").ok;
}

std::optional<JobOutcome> read_job_outcome(const std::filesystem::path& file) {
  std::ifstream in(file);
  if (!in) return std::nullopt;
  try {
    return job_outcome_from_json(nlohmann::json::parse(in));
  } catch (const nlohmann::json::exception&) {
    return std::nullopt;
  }
}

MissionResult mission_result(const Mission& mission, const std::filesystem::path& report, const std::filesystem::path& log,
                             const JobOutcome* outcome) {
  MissionResult r;
  r.mission = mission;
  if (outcome != nullptr) {
    r.wall_time_s = outcome->wall_s;
    r.exit_code = outcome->exit_code;
  }
  if (outcome != nullptr && outcome->timed_out) {
    r.outcome = "timeout";
    r.reason = "killed after the campaign's timeout (" + std::to_string(static_cast<int>(outcome->wall_s)) + " s wall)";
    return r;
  }
  std::ifstream in(report);
  if (!in) {
    r.outcome = "error";
    if (outcome != nullptr && !outcome->error.empty()) {
      r.reason = outcome->error;
    } else {
      r.reason = "no report (";
      r.reason += outcome != nullptr ? "exit code " + std::to_string(r.exit_code) : std::string("the process is unknown");
      r.reason += "; see ";
      r.reason += log.string();
      r.reason += ")";
    }
    return r;
  }
  try {
    const nlohmann::json parsed = nlohmann::json::parse(in);
    read_report(parsed, r);
    // Without a record, the run's own measure (close to the campaign's, without start-up).
    if (outcome == nullptr) r.wall_time_s = parsed.value("wall_time_s", 0.0);
  } catch (const std::exception& e) {
    r.outcome = "error";
    r.reason = "unreadable report " + report.string() + ": " + e.what();
  }
  return r;
}

}  // namespace agarre::campaign
