// A small synthetic mission run for the report tests: a series.csv with the columns of
// tasks/grasp_mission.xml and a report.json with four states, written to a fresh folder.
#pragma once

#include <string>

namespace agarre::mission::test {

// The CSV text of `rows` cycles (0.04 s apart): an approach from 0.4 s, the close from 2 s, the
// lift from 3 s.
std::string synthetic_series(int rows = 100);
std::string synthetic_report();
// A fresh folder under the test binary folder holding both files; returns its path.
std::string synthetic_run_folder(const std::string& name, bool with_report = true);
std::string write_text(const std::string& file, const std::string& text);

}  // namespace agarre::mission::test
