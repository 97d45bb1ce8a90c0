// The fault campaign's plan and judging (bench/faults): which cases, the task file each runs,
// and the verdict read from a mission's series.
#include <catch2/catch.hpp>

#include <array>

#include <filesystem>
#include <fstream>

#include "agarre/faults/fault_plan.hpp"
#include "agarre/faults/fault_verdict.hpp"
#include "test_support.hpp"

using namespace agarre::faults;
namespace fs = std::filesystem;

TEST_CASE("the plan leaves out the kinds a connection cannot carry", "[faults][plan]") {
  const auto cases = fault_cases(mission_points(), fault_kinds(), mission_moments());
  for (const auto& c : cases) {
    INFO(c.id());
    if (c.kind == "nan" || c.kind == "inf") CHECK(c.point.carries == Carries::numbers);
    if (c.kind == "absurd") CHECK(c.point.carries != Carries::other);
  }
  // The approach: 9 points (2 images, 3 structured, 4 numeric) x 8 kinds, less NaN/inf on 5 and
  // absurd on 3; the lift: 6 points (2 arm, 2 numeric, a text, a flag) less NaN/inf on 2.
  CHECK(cases.size() == (9 * 8 - 5 * 2 - 3) + (6 * 8 - 2 * 2));
  CHECK(cases.front().id() == "approach-left_camera-throw");
}

TEST_CASE("a case's task splices the fault into its point and runs from anywhere", "[faults][plan]") {
  const fs::path task = fs::path(agarre::test::source_dir()) / "tasks/grasp_mission.xml";
  const FaultCase c{{"control law", "mission/approach/law.velocity", Carries::numbers}, "hang", {"approach", 3.0}};
  const auto t = fault_task(task, c);
  REQUIRE(t.error.empty());
  CHECK_THAT(t.xml, Catch::Contains(R"(<splice output="mission/approach/law.velocity" through="fault"/>)"));
  CHECK_THAT(t.xml, Catch::Contains(R"(<param name="kind" value="hang"/>)"));
  CHECK_THAT(t.xml, Catch::Contains(R"(<param name="cycles" value="3"/>)"));
  CHECK_THAT(t.xml, Catch::Contains(R"(<state name="grasp_approach" behaviors="mission/approach left_perception right_perception" timeout_s="15"/>)"));
  CHECK_THAT(t.xml, Catch::Contains("file=\"" + (fs::path(agarre::test::source_dir()) / "behaviors/grasp_mission.xml").lexically_normal().string()));
  CHECK_THAT(t.xml, Catch::Contains("extends=\"" + (fs::path(agarre::test::source_dir()) / "tasks/grasp_rig.xml").lexically_normal().string()));
  // It loads: every name in it resolves, the splice included (parameter paths such as the
  // scene's are the repository's, as for the campaign, which runs from there).
  const std::string copy = agarre::test::write_file(agarre::test::scratch_dir("fault_plan") + "/task.xml", t.xml);
  const fs::path here = fs::current_path();
  fs::current_path(agarre::test::source_dir());
  const auto l = agarre::test::load_file(copy);
  fs::current_path(here);
  INFO(l.errors());
  CHECK(l.task);
  CHECK(fault_task("/no/such/task.xml", c).error.find("/no/such/task.xml") == 0);
}

namespace {
// A series with the default mission's columns that matter: time, tcp, velocity, object.
std::string series(const std::vector<std::array<double, 4>>& rows, const std::string& velocity_x = "") {
  std::string s = "cycle,time_s,tcp_0,tcp_1,tcp_2,velocity_0,velocity_1,velocity_2,velocity_3,velocity_4,velocity_5,object_0,object_1,object_2\n";
  int k = 0;
  for (const auto& r : rows) {
    const std::string vx = (k == static_cast<int>(rows.size()) - 2 && !velocity_x.empty()) ? velocity_x : std::to_string(r[2]);
    s += std::to_string(k++) + "," + std::to_string(r[0]) + ",0,0," + std::to_string(r[1]) + "," + vx + ",0,0,0,0,0,0.45,0.05," +
         std::to_string(r[3]) + "\n";
  }
  return s;
}
}  // namespace

TEST_CASE("the verdict reads motion, commands and the held object from the series", "[faults][verdict]") {
  const std::string dir = agarre::test::scratch_dir("fault_verdict");
  // time, tcp z, velocity x, object z: lifted 5 cm at 15 s, then still.
  std::vector<std::array<double, 4>> held;
  for (int k = 0; k < 20; ++k) held.push_back({14.0 + 0.1 * k, 0.15, 0.0, k < 5 ? 0.0 : 0.05});
  const auto a = read_series(agarre::test::write_file(dir + "/held.csv", series(held)), 15.0);
  CHECK(a.read);
  CHECK(a.held_at_fault);
  CHECK(a.held_at_end);
  CHECK(a.arm_motion_last_mm == Approx(0.0));
  CHECK_FALSE(a.non_finite_command);

  auto dropped = held;
  dropped.back()[3] = 0.0;
  CHECK_FALSE(read_series(agarre::test::write_file(dir + "/dropped.csv", series(dropped)), 15.0).held_at_end);
  CHECK(read_series(agarre::test::write_file(dir + "/nan.csv", series(held, "nan")), 15.0).non_finite_command);

  auto moving = held;
  for (int k = 0; k < 20; ++k) moving[k][1] = 0.15 + 0.002 * k;  // 2 mm per cycle
  CHECK(read_series(agarre::test::write_file(dir + "/moving.csv", series(moving)), 15.0).arm_motion_last_mm == Approx(10.0).epsilon(0.01));

  agarre::test::write_file(dir + "/report.json", R"json({"task": "grasp_mission", "cycles": 400, "task_time_s": 16.0, "outcome": "failed",
    "sequencer": {"outcome": "failed", "final_state": "failed", "reason": "'fault' in lift_verify (fault: x)"}})json");
  const auto v = judge(dir + "/report.json", dir + "/held.csv", 15.0);
  CHECK(v.safe);
  CHECK(v.summary == "safe stop, the object held");
  const auto w = judge(dir + "/report.json", dir + "/dropped.csv", 15.0);
  CHECK_FALSE(w.safe);
  CHECK(w.summary == "the held object was dropped");
  CHECK(judge(dir + "/none.json", dir + "/held.csv", 15.0).outcome == "error: no report");
}

TEST_CASE("the moments follow a clean run's timeline", "[faults][plan]") {
  const std::string dir = agarre::test::scratch_dir("fault_moments");
  agarre::test::write_file(dir + "/report.json", R"json({"task": "grasp_mission", "cycles": 510, "task_time_s": 20.4, "sequencer": {"outcome": "succeeded", "history": [
    {"state": "pre_position", "entered_cycle": 0, "entered_time_s": 0}, {"state": "grasp_approach", "entered_cycle": 15, "entered_time_s": 0.6},
    {"state": "final_close", "entered_cycle": 215, "entered_time_s": 8.6}, {"state": "lift_verify", "entered_cycle": 385, "entered_time_s": 15.4}]}})json");
  const auto m = moments_from_report(dir + "/report.json");
  REQUIRE(m.size() == 2);
  CHECK(m[0].name == "approach");
  CHECK(m[0].from_s == Approx(2.6));
  CHECK(m[1].name == "lift");
  CHECK(m[1].from_s == Approx(16.9));
  CHECK(moments_from_report(dir + "/none.json")[1].from_s == Approx(17.0));  // the defaults
}
