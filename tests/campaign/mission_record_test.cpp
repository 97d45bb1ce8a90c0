// A mission's result from the files it left (bench/campaign mission_record.hpp): what
// `--collect` reads must give the same outcome, wall time and exit code as the run, a mission
// killed on the timeout included.
#include <catch2/catch.hpp>

#include <filesystem>
#include <fstream>

#include "agarre/campaign/mission_record.hpp"

using namespace agarre::campaign;
namespace fs = std::filesystem;

namespace {

struct Scratch {
  fs::path dir = fs::temp_directory_path() / "agarre_campaign_mission_record_test";
  Scratch() {
    fs::remove_all(dir);
    fs::create_directories(dir);
  }
  ~Scratch() { fs::remove_all(dir); }
};

Mission fish() {
  Mission m;
  m.object = "toy_fish";
  m.method = "thesis";
  return m;
}

void write(const fs::path& file, const std::string& text) {
  std::ofstream out(file);
  out << text;
}

}  // namespace

TEST_CASE("a mission killed on the timeout stays a timeout, with its wall time and exit code, when collected") {
  Scratch s;
  JobOutcome killed;
  killed.timed_out = true;
  killed.wall_s = 300.4;
  killed.exit_code = -1;
  REQUIRE(write_job_outcome(s.dir / "thesis_job.json", killed));
  CHECK_FALSE(fs::exists(s.dir / "thesis_job.json.partial"));

  const std::optional<JobOutcome> read = read_job_outcome(s.dir / "thesis_job.json");
  REQUIRE(read);
  const MissionResult collected = mission_result(fish(), s.dir / "thesis.json", s.dir / "thesis.log", &*read);
  const MissionResult at_run = mission_result(fish(), s.dir / "thesis.json", s.dir / "thesis.log", &killed);
  CHECK(collected.outcome == "timeout");
  CHECK(collected.wall_time_s == Approx(300.4));
  CHECK(collected.exit_code == -1);
  CHECK(collected.reason == at_run.reason);
  CHECK(collected.reason.find("300 s wall") != std::string::npos);
}

TEST_CASE("a mission's exit code and wall time come from the record, its outcome from the report") {
  Scratch s;
  write(s.dir / "thesis.json", R"json({"outcome": "failed", "task_time_s": 8.5, "wall_time_s": 9.0,
    "sequencer": {"outcome": "failed", "final_state": "failed", "reason": "'lost' in grasp_approach", "history": []}})json");
  JobOutcome exited;
  exited.exit_code = 1;
  exited.wall_s = 11.25;
  REQUIRE(write_job_outcome(s.dir / "thesis_job.json", exited));
  const std::optional<JobOutcome> read = read_job_outcome(s.dir / "thesis_job.json");
  REQUIRE(read);
  const MissionResult r = mission_result(fish(), s.dir / "thesis.json", s.dir / "thesis.log", &*read);
  CHECK(r.outcome == "failed");
  CHECK(r.exit_code == 1);
  CHECK(r.wall_time_s == Approx(11.25));
  CHECK(r.reason.find("'lost'") != std::string::npos);
}

TEST_CASE("without a record a report gives its own wall time, and no report is an error naming the log") {
  Scratch s;
  CHECK_FALSE(read_job_outcome(s.dir / "thesis_job.json"));
  write(s.dir / "broken_job.json", "{\"exit_code\": ");
  CHECK_FALSE(read_job_outcome(s.dir / "broken_job.json"));

  const MissionResult none = mission_result(fish(), s.dir / "thesis.json", s.dir / "thesis.log", nullptr);
  CHECK(none.outcome == "error");
  CHECK(none.reason.find("thesis.log") != std::string::npos);
  CHECK(none.reason.find("exit code 0") == std::string::npos);  // nothing is known of the process: no made-up exit code

  write(s.dir / "thesis.json", R"json({"outcome": "succeeded", "task_time_s": 12.0, "wall_time_s": 7.5,
    "sequencer": {"outcome": "succeeded", "final_state": "done", "reason": "", "history": []}})json");
  const MissionResult old = mission_result(fish(), s.dir / "thesis.json", s.dir / "thesis.log", nullptr);
  CHECK(old.outcome == "succeeded");
  CHECK(old.wall_time_s == Approx(7.5));
}
