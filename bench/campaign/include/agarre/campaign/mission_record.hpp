// One mission's result from the files it left: the run report (`agarre run --report`) and the
// campaign's own record of the process (exit code, wall time, killed on the timeout), kept
// beside the report so that `--collect` gives the same outcome, wall time and exit code as the
// run that made them (a mission killed on the wall-clock limit has no report: without the
// record it would read as "error, no report").
#pragma once

#include <filesystem>
#include <optional>
#include <string>

#include <nlohmann/json.hpp>

#include "agarre/campaign/results.hpp"
#include "agarre/campaign/runner.hpp"

namespace agarre::campaign {

nlohmann::json job_outcome_json(const JobOutcome& outcome);
// Throws nlohmann::json::exception on a record of another shape.
JobOutcome job_outcome_from_json(const nlohmann::json& record);

// Writes the record to a temporary name and renames it, so that a record is whole or absent.
bool write_job_outcome(const std::filesystem::path& file, const JobOutcome& outcome);
// The record, or nothing when there is none (missions run before records existed) or it does
// not parse.
std::optional<JobOutcome> read_job_outcome(const std::filesystem::path& file);

// The mission's result: `outcome` is what the campaign saw of its process (null when nothing
// is known); a timeout stays a timeout, a missing report is an error that names the log.
MissionResult mission_result(const Mission& mission, const std::filesystem::path& report, const std::filesystem::path& log,
                             const JobOutcome* outcome);

}  // namespace agarre::campaign
