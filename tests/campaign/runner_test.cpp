// The campaign's child processes (bench/campaign runner.hpp): exit codes, logs, timeouts.
#include <catch2/catch.hpp>

#include <filesystem>
#include <fstream>
#include <iterator>

#include "agarre/campaign/runner.hpp"

using namespace agarre::campaign;

TEST_CASE("jobs run in parallel with their exit codes and logs, and a late one is killed") {
  const auto dir = std::filesystem::temp_directory_path() / "agarre_campaign_runner_test";
  std::filesystem::create_directories(dir);
  std::vector<Job> jobs;
  for (int k = 0; k < 3; ++k)
    jobs.push_back({{"/bin/sh", "-c", "echo job " + std::to_string(k) + "; exit " + std::to_string(k)}, (dir / (std::to_string(k) + ".log")).string(), 10.0});
  jobs.push_back({{"/bin/sh", "-c", "sleep 20"}, (dir / "late.log").string(), 0.3});
  jobs.push_back({{"/no/such/program"}, (dir / "missing.log").string(), 10.0});
  std::vector<JobOutcome> outcomes(jobs.size());
  std::vector<bool> seen(jobs.size(), false);
  run_jobs(jobs, 2, [&](std::size_t k, const JobOutcome& o) {
    outcomes[k] = o;
    seen[k] = true;
  });
  for (bool s : seen) CHECK(s);
  for (int k = 0; k < 3; ++k) {
    CHECK(outcomes[static_cast<std::size_t>(k)].exit_code == k);
    CHECK_FALSE(outcomes[static_cast<std::size_t>(k)].timed_out);
    std::ifstream log(dir / (std::to_string(k) + ".log"));
    const std::string text((std::istreambuf_iterator<char>(log)), std::istreambuf_iterator<char>());
    CHECK(text == "job " + std::to_string(k) + "\n");
  }
  CHECK(outcomes[3].timed_out);
  CHECK(outcomes[3].wall_s < 10.0);
  CHECK(outcomes[4].exit_code == 127);  // exec failed in the child
  std::filesystem::remove_all(dir);
}
