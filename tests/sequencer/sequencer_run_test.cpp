// The grasp-mission sequencer bound to a task and run by the executor: every transition driven
// by scripted signals, timeouts, faults, the activation mask (inactive nodes do not step, their
// consumers see absence) with one thread and two, with a hot swap, and the run's report.
#include <catch2/catch.hpp>

#include <cstdio>
#include <fstream>
#include <nlohmann/json.hpp>

#include "sequencer_support.hpp"

using namespace agarre;
using namespace agarre::test;

namespace {

const std::vector<std::string> kNodes{"sensor", "pre",    "approach", "close", "lift", "reacq",
                                      "repos",  "reopen", "retreat",  "stop",  "safety"};

Traced run_mission(const MissionSpec& spec) {
  auto l = load_with_fixture(mission_xml(spec));
  INFO(l.errors());
  REQUIRE(l.task);
  return run_traced(*l.task, kNodes);
}

const SequencerReport& report_of(const Traced& t) {
  REQUIRE(t.result.sequencer);
  return *t.result.sequencer;
}

const MissionSpec kSuccess{{{"pre", "2:positioned"}, {"approach", "3:converged"}, {"close", "2:grasped"}, {"lift", "2:verified"}}};

}  // namespace

TEST_CASE("a mission runs each state's behavior in turn and ends the run when it succeeds", "[run]") {
  const auto t = run_mission(kSuccess);
  const auto& r = report_of(t);
  CHECK(states_of(r) == "pre_position > grasp_approach > final_close > lift_verify > succeeded");
  CHECK(r.outcome == "succeeded");
  CHECK(r.reason == "object lifted and verified");
  CHECK(t.result.cycles == 9);  // the run ends after the cycle that reached the terminal state
  CHECK_THAT(t.result.stop_reason, Catch::Contains("sequencer 'mission' reached 'succeeded' (succeeded)"));
  // Nodes named in no state (sensor, safety) step in every cycle; the others in their state only.
  const std::vector<std::string> expected{
      "sensor pre safety",   "sensor pre safety",   "sensor approach safety", "sensor approach safety", "sensor approach safety",
      "sensor close safety", "sensor close safety", "sensor lift safety",     "sensor lift safety"};
  CHECK(t.stepped == expected);
  // The history: when each state was entered and left, by which event, raised by whom.
  REQUIRE(r.history.size() == 5);
  CHECK(r.history[0].entered_cycle == 0);
  REQUIRE(r.history[0].left);
  CHECK(r.history[0].left->event == "positioned");
  CHECK(r.history[0].left->signal == "positioned");
  CHECK(r.history[0].left->component == "pre");
  CHECK(r.history[0].left->cycle == 1);
  CHECK(r.history[0].left->time_s == Approx(0.1));
  CHECK(r.history[1].entered_cycle == 1);
  REQUIRE(r.history[1].left);
  CHECK(r.history[1].left->cycle == 4);
  CHECK_FALSE(r.history[4].left);
}

TEST_CASE("lost: re_acquire backs off, then the mission starts over from pre_position", "[run]") {
  const auto t = run_mission({{{"pre", "%2:positioned"}, {"approach", "2:lost 5:converged"}, {"reacq", "1:finished"},
                               {"close", "1:grasped"}, {"lift", "1:verified"}}});
  const auto& r = report_of(t);
  CHECK(states_of(r) ==
        "pre_position > grasp_approach > re_acquire > pre_position > grasp_approach > final_close > lift_verify > succeeded");
  CHECK(r.history[1].left->event == "lost");
  CHECK(r.history[2].left->event == "backed_off");
  CHECK(r.history[2].left->signal == "finished");
  CHECK(r.outcome == "succeeded");
}

TEST_CASE("infeasible: re_position, then pre_position", "[run]") {
  const auto t = run_mission({{{"pre", "%1:positioned"}, {"approach", "1:infeasible 3:converged"}, {"repos", "%2:finished"},
                               {"close", "1:grasped"}, {"lift", "1:verified"}}});
  CHECK(states_of(report_of(t)) ==
        "pre_position > grasp_approach > re_position > pre_position > grasp_approach > final_close > lift_verify > succeeded");
}

TEST_CASE("slip and contact loss: reopen, retreat and approach again until max_retries, then failed", "[run]") {
  MissionSpec spec{{{"pre", "1:positioned"},
                    {"approach", "%2:converged"},
                    {"close", "1:contact_lost %2:grasped"},
                    {"lift", "%1:slipped"},
                    {"reopen", "%1:finished"},
                    {"retreat", "%1:finished"},
                    {"stop", "%1:finished"}}};
  spec.sequencer_params = "    <param name=\"max_retries\" value=\"2\"/>\n";
  const auto t = run_mission(spec);
  const auto& r = report_of(t);
  CHECK(states_of(r) ==
        "pre_position > grasp_approach > final_close > reopen > retreat > grasp_approach > final_close > lift_verify > reopen > "
        "retreat > grasp_approach > final_close > lift_verify > safe_stop > failed");
  CHECK(r.outcome == "failed");
  CHECK(r.reason == "'slipped' in lift_verify after 2 recoveries (max_retries = 2)");
  CHECK(r.history[2].left->event == "contact_lost");
  CHECK(r.history[7].left->event == "slipped");
}

TEST_CASE("a state's timeout (task time) raises the timeout event: safe_stop, then failed", "[run]") {
  MissionSpec spec{{{"pre", "1:positioned"}, {"stop", "2:finished"}}};
  spec.state_attrs["grasp_approach"] = "timeout_s=\"0.5\"";
  const auto t = run_mission(spec);
  const auto& r = report_of(t);
  CHECK(states_of(r) == "pre_position > grasp_approach > safe_stop > failed");
  REQUIRE(r.history[1].left);
  const auto& left = *r.history[1].left;
  CHECK(left.event == "timeout");
  CHECK(left.component == "mission");  // the sequencer raised it
  CHECK(left.time_s == Approx(0.5));   // entered at 0.0, 0.5 s of task time later
  CHECK(left.cycle == 5);
  CHECK(r.reason == "'timeout' in grasp_approach (mission: no way out of 'grasp_approach' within 0.5 s)");
  CHECK(t.result.cycles == 8);
}

TEST_CASE("a timeout names the output the stepping nodes wait for, at the head of the chain of absences", "[run]") {
  MissionSpec spec{{{"pre", "1:positioned"}, {"stop", "2:finished"}}};
  spec.state_attrs["grasp_approach"] = "timeout_s=\"0.5\"";
  // ramp -> fault (drops from cycle 2) -> gain -> sink: the sink and the gain both starve; the
  // fault's output is where the values stop.
  spec.task_extra = R"(
  <component id="ramp" type="demo.ramp"/>
  <component id="gain" type="demo.gain"/>
  <component id="sink" type="demo.gain"/>
  <connect from="ramp.value" to="gain.in"/>
  <connect from="gain.out" to="sink.in"/>
  <component id="fault" type="test.fault"><param name="kind" value="drop"/><param name="from_cycle" value="2"/></component>
  <splice output="ramp.value" through="fault"/>
)";
  const auto t = run_mission(spec);
  const auto& r = report_of(t);
  CHECK(states_of(r) == "pre_position > grasp_approach > safe_stop > failed");
  CHECK(r.reason ==
        "'timeout' in grasp_approach (mission: no way out of 'grasp_approach' within 0.5 s; nothing from 'fault.out' this cycle "
        "(needed by 'gain' and others))");
}

TEST_CASE("safe_stop ends by its own default timeout when nothing signals 'stopped'", "[run]") {
  MissionSpec spec{{{"pre", "1:positioned"}, {"approach", "1:lost"}}};
  spec.sequencer_params = "    <param name=\"max_reacquire\" value=\"0\"/>\n    <param name=\"safe_stop_timeout_s\" value=\"0.3\"/>\n";
  const auto t = run_mission(spec);
  const auto& r = report_of(t);
  CHECK(states_of(r) == "pre_position > grasp_approach > safe_stop > failed");
  CHECK(r.history[2].left->event == "timeout");
  CHECK(r.history[2].left->time_s - r.history[2].entered_time_s == Approx(0.3));
  // The cause is the 'lost' signal (no detail here), not the safe stop's own timeout.
  CHECK(r.reason == "'lost' in grasp_approach after 0 recoveries (max_reacquire = 0)");
}

TEST_CASE("a failure's reason names the signal that caused it, not the safe stop's end", "[run]") {
  MissionSpec spec{{{"pre", "1:positioned"}, {"approach", "2:lost:no_object_in_the_left_image"},
                    {"stop", "1:finished:tcp_at_300_mm_gripper_open"}}};
  spec.sequencer_params = "    <param name=\"max_reacquire\" value=\"0\"/>\n";
  const auto t = run_mission(spec);
  const auto& r = report_of(t);
  CHECK(states_of(r) == "pre_position > grasp_approach > safe_stop > failed");
  CHECK(r.reason == "'lost' in grasp_approach after 0 recoveries (max_reacquire = 0) (approach: no_object_in_the_left_image)");
}

TEST_CASE("a component's failed step is a fault: safe_stop, then failed, with the exception's text", "[run]") {
  MissionSpec spec{{{"pre", "1:positioned"}, {"stop", "1:finished"}}};
  spec.params["approach"] = "<param name=\"throw_at\" value=\"2\"/>";
  const auto t = run_mission(spec);
  const auto& r = report_of(t);
  CHECK(states_of(r) == "pre_position > grasp_approach > safe_stop > failed");
  CHECK(r.history[1].left->event == "fault");
  CHECK(r.history[1].left->signal == "failed");
  CHECK(r.history[1].left->component == "approach");
  CHECK(r.reason == "'fault' in grasp_approach (approach: scripted failure)");
  CHECK_FALSE(t.result.ok());  // the failure is in the run's failures too
}

TEST_CASE("a run that stops before a terminal state reports the mission unfinished", "[run]") {
  auto l = load_with_fixture(mission_xml({{{"pre", "1:positioned"}}}));
  REQUIRE(l.task);
  l.task->settings().cycles = 5;
  Executor ex(*l.task);
  const auto r = ex.run();
  REQUIRE(r.sequencer);
  CHECK(r.sequencer->outcome == "unfinished");
  CHECK(r.sequencer->final_state == "grasp_approach");
  CHECK(r.sequencer->reason == "the run stopped in state 'grasp_approach' (cycles)");
}

TEST_CASE("inactive nodes are not stepped and their consumers see absence, with one thread or two", "[mask]") {
  // sensor (always active) reads approach.out: present only while grasp_approach runs.
  MissionSpec spec = kSuccess;
  spec.task_extra = "  <connect from=\"approach.out\" to=\"sensor.in\"/>\n";
  for (const char* threads : {"1", "2"}) {
    INFO("threads " << threads);
    auto s = spec;
    s.task_extra += "  <executor threads=\"" + std::string(threads) + "\"/>\n";
    auto l = load_with_fixture(mission_xml(s));
    INFO(l.errors());
    REQUIRE(l.task);
    std::vector<int> saw;
    std::vector<std::string> stepped;
    Executor ex(*l.task);
    const auto r = ex.run([&](const CycleReport&) {
      const bool* v = output_value<bool>(*l.task, "sensor", "saw_input");
      saw.push_back(v && *v ? 1 : 0);
      std::string line;
      for (const auto& n : kNodes)
        if (output_value<double>(*l.task, n, "out")) line += (line.empty() ? "" : " ") + n;
      stepped.push_back(line);
    });
    CHECK(saw == std::vector<int>{0, 0, 1, 1, 1, 0, 0, 0, 0});
    CHECK(stepped == run_mission(kSuccess).stepped);
    REQUIRE(r.sequencer);
    CHECK(r.sequencer->outcome == "succeeded");
  }
}

TEST_CASE("the mask is by node: a component swapped while inactive stays inactive until its state", "[mask]") {
  auto l = load_with_fixture(mission_xml(kSuccess));
  REQUIRE(l.task);
  Executor ex(*l.task);
  REQUIRE(ex.start());
  const auto approach = l.task->find("approach");
  CHECK_FALSE(ex.active(approach));
  std::string error;
  auto replacement = l.host->create("seqtest.script", error);
  REQUIRE(replacement);
  REQUIRE(replacement->set_parameter_text("raise", "1:converged") == std::nullopt);
  REQUIRE_FALSE(ex.replace(approach, std::move(replacement), Task::ReplacementOptions{false, {}, false}));
  ex.step_cycle(0.0);
  CHECK_FALSE(output_value<double>(*l.task, "approach", "out"));
  ex.step_cycle(0.1);  // pre raises positioned: grasp_approach from the next cycle
  CHECK(ex.active(approach));
  ex.step_cycle(0.2);  // the replacement's first step raises converged at once
  CHECK(output_value<double>(*l.task, "approach", "out"));
  CHECK(ex.sequencer()->report().final_state == "final_close");
  ex.stop();
}

TEST_CASE("the executor's activation mask works without a sequencer", "[mask]") {
  auto l = load_with_fixture(R"(<task><clock mode="free" period="0.1"/>
  <component id="a" type="seqtest.script"/><component id="b" type="seqtest.script"/>
  <connect from="a.out" to="b.in"/></task>)");
  REQUIRE(l.task);
  Executor ex(*l.task);
  REQUIRE(ex.start());
  ex.set_active(l.task->find("a"), false);
  ex.step_cycle(0.0);
  CHECK_FALSE(output_value<double>(*l.task, "a", "out"));
  REQUIRE(output_value<bool>(*l.task, "b", "saw_input"));
  CHECK_FALSE(*output_value<bool>(*l.task, "b", "saw_input"));
  ex.set_active(l.task->find("a"), true);
  ex.step_cycle(0.1);
  CHECK(*output_value<bool>(*l.task, "b", "saw_input"));
  CHECK(*output_value<double>(*l.task, "a", "out") == 1.0);  // it had not stepped before
  ex.stop();
}

TEST_CASE("agarre run prints the mission's progress and writes its history and outcome in the report", "[cli]") {
  const auto dir = scratch_dir("sequencer_cli");
  MissionSpec spec{{{"pre", "2:positioned"}, {"approach", "1:lost"}, {"stop", "1:finished"}}};
  spec.sequencer_params = "    <param name=\"max_reacquire\" value=\"0\"/>\n";
  const auto file = write_file(dir + "/mission.xml", mission_xml(spec));
  const std::string cmd = std::string(AGARRE_CLI_PATH) + " --plugin-path " + SEQTEST_PLUGIN_DIR + " run " + file +
                          " --quiet --report " + dir + "/report.json 2>&1";
  FILE* p = popen(cmd.c_str(), "r");
  REQUIRE(p);
  std::string out;
  char buf[4096];
  while (const auto n = fread(buf, 1, sizeof buf, p)) out.append(buf, n);
  const int status = pclose(p);
  INFO(out);
  CHECK(WEXITSTATUS(status) == 1);  // the mission failed: so did the run
  CHECK_THAT(out, Catch::Contains("[0.1 s] pre_position -> grasp_approach (positioned from pre)"));
  CHECK_THAT(out, Catch::Contains("[0.2 s] grasp_approach -> safe_stop (lost from approach)"));
  CHECK_THAT(out, Catch::Contains("[0.3 s] safe_stop -> failed (stopped, signal 'finished' from stop)"));
  std::ifstream in(dir + "/report.json");
  const auto j = nlohmann::json::parse(in);
  CHECK(j["outcome"] == "failed");
  const auto& s = j["sequencer"];
  CHECK(s["name"] == "mission");
  CHECK(s["type"] == "sequencing.grasp_mission");
  CHECK(s["reason"] == "'lost' in grasp_approach after 0 recoveries (max_reacquire = 0)");
  REQUIRE(s["history"].size() == 4);
  CHECK(s["history"][1]["state"] == "grasp_approach");
  CHECK(s["history"][1]["entered_cycle"] == 1);
  CHECK(s["history"][1]["left_cycle"] == 2);
  CHECK(s["history"][1]["event"] == "lost");
  CHECK(s["history"][1]["component"] == "approach");
  CHECK(s["history"][1]["to"] == "safe_stop");
  CHECK_FALSE(s["history"][3].contains("left_cycle"));
}
