// Helpers of the sequencer tests: load a task against the in-tree plugins and the seqtest
// fixture, run it and record which nodes stepped in each cycle.
#pragma once

#include <map>
#include <string>
#include <vector>

#include "test_support.hpp"

namespace agarre::test {

// Loads XML text with the in-tree plugins and the seqtest fixture on the search path.
Loaded load_with_fixture(const std::string& xml, const std::string& path = "mission.xml");

// The nodes whose 'out' output was written (they stepped), per cycle, as "a b c".
struct Traced {
  RunResult result;
  std::vector<std::string> stepped;
};
Traced run_traced(Task& task, const std::vector<std::string>& nodes);

// The grasp-mission task: one seqtest.script per state ("pre", "approach", "close", "lift",
// "reacq", "repos", "reopen", "retreat", "stop"), a "sensor" and a "safety" named in no state.
struct MissionSpec {
  MissionSpec(std::map<std::string, std::string> scripts = {}) : raise(std::move(scripts)) {}  // NOLINT: implicit on purpose
  std::map<std::string, std::string> raise;        // node -> its `raise` script
  std::map<std::string, std::string> params;       // node -> more <param> elements
  std::map<std::string, std::string> state_attrs;  // state -> more attributes of its <state>
  std::string sequencer_params;                    // <param> elements of the <sequencer>
  std::string task_extra;                          // more task elements (connections, executor)
};
std::string mission_xml(const MissionSpec& spec);

// The states of a report's history, as "a > b > c".
std::string states_of(const SequencerReport& r);

}  // namespace agarre::test
