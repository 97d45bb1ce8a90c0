// Short grasp missions in the simulator (issue 8): the whole default mission run by the agarre
// command, with the floating gripper and with the arm; the outcome is checked against the ground
// truth (sim.ground_truth's object pose in the mission's CSV series): the object rose by the
// lift, and the sequencer reports success. The video keeps one frame and the hold is shortened.
#include <sys/wait.h>

#include <catch2/catch.hpp>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>
#include <vector>

#include "test_support.hpp"

namespace {

struct MissionRun {
  int exit_code = -1;
  std::string log;
  nlohmann::json report;
  double object_start_z = 0.0, object_end_z = 0.0;
};

std::vector<std::string> split(const std::string& line) {
  std::vector<std::string> out;
  std::string cell;
  bool quoted = false;
  for (char c : line) {
    if (c == '"') quoted = !quoted;
    else if (c == ',' && !quoted) out.push_back(std::exchange(cell, {}));
    else cell += c;
  }
  out.push_back(cell);
  return out;
}

MissionRun run_mission(const std::string& task, const std::string& extra_args = "", const std::string& tag = "") {
  const std::filesystem::path dir = std::filesystem::temp_directory_path() / ("agarre_mission_" + task + tag);
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  // The task's relative paths (scene, landmark) are the repository's.
  const std::string cmd = "cd " + agarre::test::source_dir() + " && " + AGARRE_CLI_PATH + " run tasks/" + task +
                          ".xml --quiet --report " + (dir / "report.json").string() + " --set series.file=" +
                          (dir / "series.csv").string() + " --set video.video=" + (dir / "mission.avi").string() +
                          " --set video.every=1000000 --set mission/lift.hold_s=0.5 " + extra_args + " 2>&1";
  MissionRun run;
  FILE* p = popen(cmd.c_str(), "r");
  REQUIRE(p);
  char buf[4096];
  while (const auto n = fread(buf, 1, sizeof buf, p)) run.log.append(buf, n);
  run.exit_code = WEXITSTATUS(pclose(p));
  std::ifstream report(dir / "report.json");
  if (report) run.report = nlohmann::json::parse(report, nullptr, false);
  std::ifstream series(dir / "series.csv");
  std::string line;
  std::getline(series, line);
  const std::vector<std::string> header = split(line);
  const auto column = std::find(header.begin(), header.end(), "object_2") - header.begin();
  bool first = true;
  while (std::getline(series, line)) {
    const std::vector<std::string> cells = split(line);
    if (static_cast<std::size_t>(column) >= cells.size() || cells[column].empty()) continue;
    const double z = std::stod(cells[column]);
    if (first) run.object_start_z = z;
    first = false;
    run.object_end_z = z;
  }
  return run;
}

void check_lifted(const MissionRun& run) {
  INFO(run.log);
  CHECK(run.exit_code == 0);
  REQUIRE(run.report.is_object());
  CHECK(run.report.value("outcome", "") == "succeeded");
  CHECK(run.report["sequencer"].value("final_state", "") == "succeeded");
  // The ground truth: the object rose with the gripper (lift_m = 0.10 m).
  CHECK(run.object_end_z - run.object_start_z > 0.08);
}

}  // namespace

TEST_CASE("the floating gripper grasps the scene's object from rendered images and lifts it", "[mission][sim]") {
  check_lifted(run_mission("grasp_mission_floating"));
}

TEST_CASE("the arm grasps the scene's object from rendered images and lifts it", "[mission][sim]") {
  const MissionRun run = run_mission("grasp_mission");
  check_lifted(run);
  // With the simulated head's exact calibration the approach converges under its 2.5 px
  // threshold; it used to settle at 5.5 px (a B-spline set up again on every frame moved the
  // tracked grasp points by a pixel or two, issue 24).
  std::string converged;
  for (const nlohmann::json& signal : run.report.value("signals", nlohmann::json::array()))
    if (signal.value("name", "") == "converged") converged = signal.value("detail", "");
  INFO(converged);
  CHECK(converged.find("converged: error") != std::string::npos);
  CHECK(converged.find("settled") == std::string::npos);
}

TEST_CASE("a safe stop during the lift keeps the object in the gripper", "[mission][sim]") {
  // A lift of 50 cm leaves the workspace: the guard trips mid-lift and the mission stops safely.
  const MissionRun run = run_mission("grasp_mission", "--set mission/lift.lift_m=0.5", "_lift_too_high");
  INFO(run.log);
  REQUIRE(run.report.is_object());
  CHECK(run.report.value("outcome", "") == "failed");
  const nlohmann::json& history = run.report["sequencer"]["history"];
  bool stopped_holding = false;
  for (const nlohmann::json& step : history)
    if (step.value("state", "") == "safe_stop" && step.value("detail", "").find("gripper hold (an object was held)") != std::string::npos)
      stopped_holding = true;
  CHECK(stopped_holding);
  // The ground truth: the object is still up with the gripper when the run ends, not on the table.
  CHECK(run.object_end_z - run.object_start_z > 0.05);
}
