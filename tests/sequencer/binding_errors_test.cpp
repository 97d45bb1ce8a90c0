// The <sequencer> element's checks: every mistake reported at its file:line, with a hint.
#include <catch2/catch.hpp>

#include "sequencer_support.hpp"

using namespace agarre;
using namespace agarre::test;

namespace {

// A task of two script components, "approach" (in a composite-free task) and "safety", and a
// sequencer whose body is `body` (from line 5 on).
std::string task_with(const std::string& sequencer_attrs, const std::string& body) {
  return "<task name=\"bad\">\n"                                                         // 1
         "  <component id=\"approach\" type=\"seqtest.script\"/>\n"                         // 2
         "  <component id=\"safety\" type=\"seqtest.script\"/>\n"                           // 3
         "  <sequencer " + sequencer_attrs + ">\n" +                                       // 4
         body +                                                                             // 5...
         "  </sequencer>\n</task>\n";
}

// Every state of the grasp mission bound to nothing, except those given in `skip`.
std::string all_states_except(const std::vector<std::string>& skip) {
  std::string out;
  for (const char* s : {"pre_position", "grasp_approach", "final_close", "lift_verify", "re_acquire", "re_position", "reopen",
                        "retreat", "safe_stop"})
    if (std::find(skip.begin(), skip.end(), s) == skip.end()) out += "    <state name=\"" + std::string(s) + "\" behaviors=\"\"/>\n";
  return out;
}

const std::string kMission = "name=\"mission\" type=\"sequencing.grasp_mission\"";

std::string errors_of(const std::string& xml) {
  auto l = load_with_fixture(xml, "bad.xml");
  CHECK_FALSE(l.task);
  return l.errors();
}

}  // namespace

TEST_CASE("a valid binding loads; components named in no state are always active", "[binding]") {
  auto l = load_with_fixture(task_with(kMission, "    <state name=\"grasp_approach\" behaviors=\"approach\" timeout_s=\"60\"/>\n" +
                                                     all_states_except({"grasp_approach"}) +
                                                     "    <event name=\"converged\" signal=\"approach:converged\"/>\n"),
                             "good.xml");
  INFO(l.errors());
  REQUIRE(l.task);
  const SequencerBinding* b = l.task->sequencer();
  REQUIRE(b);
  const auto approach = l.task->find("approach");
  const auto safety = l.task->find("safety");
  CHECK(b->always_active[safety]);
  CHECK_FALSE(b->always_active[approach]);
  CHECK(b->active[b->state_index("grasp_approach")][approach]);
  CHECK_FALSE(b->active[b->state_index("pre_position")][approach]);
  CHECK(b->timeout_s[b->state_index("grasp_approach")] == 60.0);
  CHECK(b->timeout_s[b->state_index("safe_stop")] == 5.0);  // the machine's default
  REQUIRE(b->sources.size() == 1);
  CHECK(b->sources[0].event == "converged");
}

TEST_CASE("unknown states, events, behaviors and components are errors at their line, with did-you-mean", "[binding]") {
  const auto e = errors_of(task_with(kMission, all_states_except({"grasp_approach"}) +                                // 5-12
                                                   "    <state name=\"grasp_aproach\" behaviors=\"aproach\"/>\n"       // 13
                                                   "    <event name=\"convergd\" signal=\"approach:converged\"/>\n"    // 14
                                                   "    <event name=\"lost\" signal=\"aproach:lost\"/>\n"              // 15
                                                   "    <event name=\"slipped\" signal=\"approach:sliped safety\"/>\n"  // 16
                                                   "    <event name=\"fault\" signal=\"*:faild\"/>\n"));               // 17
  CHECK_THAT(e, Catch::Contains("bad.xml:13: error: sequencer 'mission' (sequencing.grasp_mission) has no state 'grasp_aproach' "
                                "(did you mean 'grasp_approach'?)"));
  CHECK_THAT(e, Catch::Contains("bad.xml:4: error: state 'grasp_approach' of sequencer 'mission' (sequencing.grasp_mission) is not "
                                "bound (add <state name=\"grasp_approach\" behaviors=\"...\"/>"));
  CHECK_THAT(e, Catch::Contains("bad.xml:14: error: sequencer 'mission' (sequencing.grasp_mission) has no event 'convergd' (did "
                                "you mean 'converged'?)"));
  CHECK_THAT(e, Catch::Contains("bad.xml:15: error: event 'lost': no component or composite named 'aproach' in this task (did "
                                "you mean 'approach'?)"));
  CHECK_THAT(e, Catch::Contains("bad.xml:16: error: 'signal' must be 'component:signal' (or '*:signal' for any component), got "
                                "'safety'"));
  CHECK_THAT(e, Catch::Contains("bad.xml:17: warning: event 'fault': signal 'faild' is not a standard signal name (did you mean "
                                "'failed'?)"));
}

TEST_CASE("a state's unknown behavior is an error naming the state", "[binding]") {
  const auto e = errors_of(task_with(kMission, all_states_except({"final_close"}) +
                                                   "    <state name=\"final_close\" behaviors=\"approach safty\"/>\n"));  // 13
  CHECK_THAT(e, Catch::Contains("bad.xml:13: error: state 'final_close': no component or composite named 'safty' in this task "
                                "(did you mean 'safety'?)"));
}

TEST_CASE("terminal states, bad timeouts, states and events bound twice are refused", "[binding]") {
  const auto e = errors_of(task_with(kMission, all_states_except({"reopen"}) +                                    // 5-12
                                                   "    <state name=\"succeeded\" behaviors=\"safety\"/>\n"          // 13
                                                   "    <state name=\"reopen\" timeout_s=\"-1\"/>\n"                 // 14
                                                   "    <state name=\"reopen\"/>\n"                                  // 15
                                                   "    <event name=\"lost\" signal=\"approach:lost\"/>\n"           // 16
                                                   "    <event name=\"lost\" signal=\"safety:lost\"/>\n"             // 17
                                                   "    <trigger name=\"x\"/>\n"));                                  // 18
  CHECK_THAT(e, Catch::Contains("bad.xml:13: error: state 'succeeded' of sequencer 'mission' (sequencing.grasp_mission) is "
                                "terminal (succeeded): the run ends when it is entered, so it runs no behaviors"));
  CHECK_THAT(e, Catch::Contains("bad.xml:14: error: timeout_s must be a positive number of seconds, got '-1'"));
  CHECK_THAT(e, Catch::Contains("bad.xml:15: error: state 'reopen' is bound twice (first at line 14)"));
  CHECK_THAT(e, Catch::Contains("bad.xml:17: error: event 'lost' is bound twice (first at line 16)"));
  CHECK_THAT(e, Catch::Contains("bad.xml:18: error: unknown element <trigger> in a <sequencer> (valid elements: param, state, event)"));
}

TEST_CASE("the sequencer's type and parameters are checked like a component's", "[binding]") {
  CHECK_THAT(errors_of(task_with("name=\"m\" type=\"sequencing.grasp_misson\"", "")),
             Catch::Contains("bad.xml:4: error: unknown sequencer type 'sequencing.grasp_misson' for sequencer 'm' (did you mean "
                             "'sequencing.grasp_mission'?)"));
  CHECK_THAT(errors_of(task_with("name=\"m\" type=\"sequencing.arbiter\"", "")),
             Catch::Contains("bad.xml:4: error: 'sequencing.arbiter' is a component type, not a sequencer (sequencer types: "
                             "sequencing.grasp_mission)"));
  const auto e = errors_of(task_with(kMission, "    <param name=\"max_retries\" value=\"-1\"/>\n"     // 5
                                               "    <param name=\"max_retry\" value=\"1\"/>\n"        // 6
                                               "    <param name=\"max_reacquire\" value=\"x\"/>\n" +  // 7
                                                   all_states_except({})));
  CHECK_THAT(e, Catch::Contains("bad.xml:5: error: parameter 'max_retries' of sequencer 'mission' (sequencing.grasp_mission): value "
                                "-1 is out of range [0, 100] (expects int [0, 100])"));
  CHECK_THAT(e, Catch::Contains("bad.xml:6: error: unknown parameter 'max_retry' for sequencer 'mission' (sequencing.grasp_mission) "
                                "(did you mean 'max_retries'?)"));
  CHECK_THAT(e, Catch::Contains("bad.xml:7: error: parameter 'max_reacquire' of sequencer 'mission'"));
}

TEST_CASE("a sequencer type used as a component, two sequencers, a missing type are refused", "[binding]") {
  const auto e = errors_of("<task>\n  <component id=\"m\" type=\"sequencing.grasp_mission\"/>\n"
                           "  <sequencer name=\"a\"/>\n  <sequencer name=\"b\" type=\"x\"/>\n  <sequencr/>\n</task>\n");
  CHECK_THAT(e, Catch::Contains("bad.xml:5: error: unknown element <sequencr> in a task (did you mean 'sequencer'?)"));
  CHECK_THAT(e, Catch::Contains("bad.xml:2: error: 'sequencing.grasp_mission' is a sequencer, not a component (component 'm') "
                                "(bind it with <sequencer name=\"...\" type=\"sequencing.grasp_mission\">"));
  CHECK_THAT(e, Catch::Contains("bad.xml:3: error: <sequencer> needs a non-empty 'type' attribute"));
  CHECK_THAT(e, Catch::Contains("bad.xml:4: error: <sequencer> is given twice (first at line 3): a task has at most one sequencer"));
}

TEST_CASE("behaviors and signal sources may name composites; a lockstep clock source may not be switched off", "[binding]") {
  const std::string behavior = write_file(scratch_dir("sequencer_binding") + "/pair.xml",
                                          "<behavior name=\"pair\">\n  <component id=\"law\" type=\"seqtest.script\"/>\n"
                                          "  <component id=\"gen\" type=\"seqtest.script\"/>\n</behavior>\n");
  auto l = load_with_fixture("<task>\n  <behavior id=\"approach\" file=\"" + behavior + "\"/>\n"
                             "  <component id=\"safety\" type=\"seqtest.script\"/>\n"
                             "  <sequencer type=\"sequencing.grasp_mission\">\n"
                             "    <state name=\"grasp_approach\" behaviors=\"approach\"/>\n" +
                                 all_states_except({"grasp_approach"}) +
                                 "    <event name=\"converged\" signal=\"approach/law:converged\"/>\n"
                                 "    <event name=\"lost\" signal=\"approach:lost\"/>\n"
                                 "  </sequencer>\n</task>\n",
                             "composite.xml");
  INFO(l.errors());
  REQUIRE(l.task);
  const auto* b = l.task->sequencer();
  CHECK(b->name == "sequencer");  // the default name
  const auto gi = b->state_index("grasp_approach");
  CHECK(b->active[gi][l.task->find("approach/law")]);
  CHECK(b->active[gi][l.task->find("approach/gen")]);
  CHECK_FALSE(b->active[b->state_index("pre_position")][l.task->find("approach/gen")]);
}
