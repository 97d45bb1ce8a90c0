// Child processes for the grasp campaign: up to `jobs` at once, each with its output in a log
// file and a wall-clock timeout after which its whole process group is killed.
#pragma once

#include <functional>
#include <string>
#include <vector>

namespace agarre::campaign {

struct Job {
  std::vector<std::string> argv;  // argv[0] is the program's path
  std::string log_file;           // stdout and stderr
  double timeout_s = 600.0;
};

struct JobOutcome {
  int exit_code = -1;      // -1 when it could not be started or was killed
  bool timed_out = false;
  double wall_s = 0.0;
  std::string error;       // why it could not be started
};

// Runs every job, `jobs` at a time, in order of start; `done(index, outcome)` is called from
// this thread as each one ends. SIGINT or SIGTERM kills the running ones (reported as timed
// out) and skips the rest, which are not reported.
void run_jobs(const std::vector<Job>& list, int jobs, const std::function<void(std::size_t, const JobOutcome&)>& done);

}  // namespace agarre::campaign
