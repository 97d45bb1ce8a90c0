// The readers of a run's files (series_table.hpp, run_report.hpp) on good and bad files: every
// complaint names the file and the line (CSV, JSON syntax) or the key (JSON content).
#include <catch2/catch.hpp>

#include <cmath>

#include "agarre/mission/run_report.hpp"
#include "agarre/mission/series_table.hpp"
#include "synthetic_run.hpp"

using namespace agarre::mission;

namespace {

std::string csv_error(const std::string& text) {
  auto r = parse_series_csv(text, "s.csv");
  return std::holds_alternative<std::string>(r) ? std::get<std::string>(r) : "";
}

std::string json_error(const std::string& text) {
  auto r = parse_run_report(text, "r.json");
  return std::holds_alternative<std::string>(r) ? std::get<std::string>(r) : "";
}

}  // namespace

TEST_CASE("the series reader keeps numbers, absent cells and quoted text") {
  auto r = parse_series_csv("cycle,time_s,a_0,law\n0,0,1.5,\"x, \"\"y\"\"\"\n1,0.04,,\n", "s.csv");
  REQUIRE(std::holds_alternative<SeriesTable>(r));
  const auto& t = std::get<SeriesTable>(r);
  CHECK(t.rows() == 2);
  CHECK(t.columns == std::vector<std::string>{"cycle", "time_s", "a_0", "law"});
  CHECK(t.numbers[2][0] == 1.5);
  CHECK(std::isnan(t.numbers[2][1]));
  CHECK(t.texts[3][0] == "x, \"y\"");
  CHECK(t.texts[3][1].empty());
  CHECK(t.column("law") == 3);
  CHECK(t.column("nope") == -1);
}

TEST_CASE("the series reader reads the synthetic mission series") {
  auto r = parse_series_csv(test::synthetic_series(30), "s.csv");
  REQUIRE(std::holds_alternative<SeriesTable>(r));
  CHECK(std::get<SeriesTable>(r).rows() == 30);
  CHECK(std::get<SeriesTable>(r).has("velocity_5"));
}

TEST_CASE("the series reader names the file and line of a bad record") {
  CHECK(csv_error("") == "s.csv:1: empty file (expected the header 'cycle,time_s,...')");
  CHECK(csv_error("time,x\n1,2\n").rfind("s.csv:1: the header must start with 'cycle,time_s'", 0) == 0);
  CHECK(csv_error("cycle,time_s,x\n0,0,1\n1,0.04\n") == "s.csv:3: 2 fields, the header has 3");
  CHECK(csv_error("cycle,time_s,x\n0,0,1\n1,0.04,abc\n") == "s.csv:3: column 'x': 'abc' is not a number (text cells are quoted)");
  CHECK(csv_error("cycle,time_s,x\n0,0,1\n1,0.04,\"open\n") == "s.csv:3: a quoted field is not closed before the end of the file");
  CHECK(csv_error("cycle,time_s,x\n0,0,\"a\"b\n") == "s.csv:2: text after the closing quote of field 3");
  CHECK(csv_error("cycle,time_s,x\n,0,1\n") == "s.csv:2: column 'cycle' needs a number on every row");
  CHECK(csv_error("cycle,time_s,x,x\n") == "s.csv:1: column 'x' appears twice");
  // A text cell with a line break: the next record's line is still right.
  CHECK(csv_error("cycle,time_s,t\n0,0,\"two\nlines\"\n1,0.04,oops\n") == "s.csv:4: column 't': 'oops' is not a number (text cells are quoted)");
}

TEST_CASE("the series reader names a missing file") {
  auto r = read_series_csv("/nonexistent/series.csv");
  REQUIRE(std::holds_alternative<std::string>(r));
  CHECK(std::get<std::string>(r).rfind("/nonexistent/series.csv: cannot open", 0) == 0);
}

TEST_CASE("the report reader reads the states, signals and outcome") {
  auto r = parse_run_report(test::synthetic_report(), "r.json");
  REQUIRE(std::holds_alternative<RunReport>(r));
  const auto& rep = std::get<RunReport>(r);
  CHECK(rep.task == "synthetic_mission");
  CHECK(rep.outcome == "succeeded");
  CHECK(rep.reason == "object lifted and verified");
  REQUIRE(rep.history.size() == 5);
  CHECK(rep.history[1].state == "grasp_approach");
  CHECK(rep.history[1].left);
  CHECK(rep.history[1].to == "final_close");
  CHECK(rep.history[1].left_time_s == Approx(2.0));
  CHECK_FALSE(rep.history[4].left);
  REQUIRE(rep.signals.size() == 1);
  CHECK(rep.signals[0].name == "positioned");
  REQUIRE(first_visit(rep, "lift_verify") != nullptr);
  CHECK(first_visit(rep, "lift_verify")->entered_cycle == 75);
  CHECK(first_visit(rep, "re_acquire") == nullptr);
}

TEST_CASE("a report without a sequencer is unfinished") {
  auto r = parse_run_report(R"({"task": "t", "cycles": 3, "task_time_s": 0.12})", "r.json");
  REQUIRE(std::holds_alternative<RunReport>(r));
  CHECK_FALSE(std::get<RunReport>(r).has_sequencer);
  CHECK(std::get<RunReport>(r).outcome == "unfinished");
}

TEST_CASE("the report reader names the line of a syntax error and the key of a content error") {
  CHECK(json_error("{\n  \"task\": \"t\",\n  \"cycles\": 3,,\n}").rfind("r.json:3: not valid JSON (", 0) == 0);
  CHECK(json_error("{\"task\": \"t\", \"cycles\": 3").rfind("r.json:1: not valid JSON", 0) == 0);
  CHECK(json_error("[1, 2]") == "r.json:1: expected a JSON object (an agarre run report), found array");
  CHECK(json_error(R"({"cycles": 3, "task_time_s": 1})") == "r.json: key 'task' is missing");
  CHECK(json_error(R"({"task": 1, "cycles": 3, "task_time_s": 1})") == "r.json: key 'task': expected a string, found number");
  CHECK(json_error(R"({"task": "t", "cycles": 3, "task_time_s": 1, "sequencer": {"outcome": "failed", "history": [{"state": "a"}]}})") ==
        "r.json: key 'sequencer.history[0].entered_cycle' is missing");
  CHECK(json_error(R"({"task": "t", "cycles": 3, "task_time_s": 1, "sequencer": {"outcome": "failed", "history": [3]}})") ==
        "r.json: key 'sequencer.history[0]': expected an object, found number");
  CHECK(json_error(R"({"task": "t", "cycles": 3, "task_time_s": 1, "signals": {}})") ==
        "r.json: key 'signals': expected an array, found object");
  auto missing = read_run_report("/nonexistent/report.json");
  REQUIRE(std::holds_alternative<std::string>(missing));
  CHECK(std::get<std::string>(missing).rfind("/nonexistent/report.json: cannot open", 0) == 0);
}
