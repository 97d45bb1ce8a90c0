// Reports, Wilson intervals and summaries of the campaign (bench/campaign results.hpp), from
// synthetic reports shaped like `agarre run --report`'s (docs/mission.md).
#include <catch2/catch.hpp>

#include "agarre/campaign/results.hpp"

using namespace agarre::campaign;

namespace {

nlohmann::json failed_report() {
  return nlohmann::json::parse(R"json({
    "outcome": "failed", "task_time_s": 8.32,
    "sequencer": {"outcome": "failed", "final_state": "failed",
      "reason": "'infeasible' in grasp_approach after 3 recoveries (max_reposition = 3) (mission/halt: tcp at 288 mm, gripper open)",
      "history": [
        {"state": "pre_position", "to": "grasp_approach", "event": "positioned"},
        {"state": "grasp_approach", "to": "re_position", "event": "infeasible"},
        {"state": "re_position", "to": "pre_position", "event": "repositioned"},
        {"state": "grasp_approach", "to": "safe_stop", "event": "infeasible", "detail": "the grasp is 99.7 mm wide"},
        {"state": "safe_stop", "to": "failed", "event": "stopped"},
        {"state": "failed"}]}})json");
}

MissionResult result(const std::string& object, const std::string& method, bool ok, double wall, const std::string& reason = "") {
  MissionResult r;
  r.mission.object = object;
  r.mission.method = method;
  r.outcome = ok ? "succeeded" : "failed";
  r.reason = ok ? "object lifted and verified" : reason;
  r.wall_time_s = wall;
  r.sim_time_s = wall / 2;
  return r;
}

}  // namespace

TEST_CASE("a report gives the outcome, the reason and the state the mission gave up in") {
  MissionResult r;
  read_report(failed_report(), r);
  CHECK(r.outcome == "failed");
  CHECK(r.failed_state == "grasp_approach");
  CHECK(r.cause == "infeasible; infeasible: the grasp is 99.7 mm wide");
  CHECK(r.sim_time_s == Approx(8.32));
  CHECK(reason_key(r.reason) == "'infeasible' in grasp_approach after 3 recoveries (max_reposition = 3)");
  MissionResult ok;
  read_report(nlohmann::json::parse(R"json({"outcome": "succeeded", "task_time_s": 27.9,
      "sequencer": {"reason": "object lifted and verified", "history": [{"state": "lift_verify", "to": "succeeded"}, {"state": "succeeded"}]}})json"),
              ok);
  CHECK(ok.outcome == "succeeded");
  CHECK(ok.failed_state.empty());
  MissionResult bare;
  read_report(nlohmann::json::parse(R"json({"stop_reason": "cycle limit"})json"), bare);
  CHECK(bare.outcome == "unfinished");
  CHECK(bare.reason == "cycle limit");
  CHECK(reason_key("'timeout' in grasp_approach (mission: no way out)") == "'timeout' in grasp_approach");
  CHECK(reason_key("'lost' in grasp_approach (mission/pre: object at (319.4, 239.5) px)") == "'lost' in grasp_approach");
  CHECK(reason_key("killed after the campaign's timeout (300 s wall)") == "killed after the campaign's timeout (300 s wall)");
}

TEST_CASE("the Wilson interval matches its closed form and stays inside [0, 1]") {
  // 9 of 10: centre (0.9 + 1.92/10) / 1.384, half-width 1.96 / 1.384 * sqrt(0.009 + 0.0096): [0.596, 0.982]
  const Interval a = wilson(9, 10);
  CHECK(a.low == Approx(0.5958).margin(1e-3));
  CHECK(a.high == Approx(0.9821).margin(1e-3));
  const Interval all = wilson(20, 20);
  CHECK(all.high == Approx(1.0));
  CHECK(all.low == Approx(0.8389).margin(1e-3));
  const Interval none = wilson(0, 20);
  CHECK(none.low == Approx(0.0));
  CHECK(none.high == Approx(0.1611).margin(1e-3));
  const Interval empty = wilson(0, 0);
  CHECK(empty.low == 0.0);
  CHECK(empty.high == 1.0);
  // More missions, narrower interval around the same rate.
  CHECK(wilson(90, 100).high - wilson(90, 100).low < a.high - a.low);
}

TEST_CASE("the summary counts per method and object, per method overall, reasons and median times") {
  const std::vector<MissionResult> rs{
      result("fish", "thesis", true, 30), result("fish", "thesis", true, 20), result("fish", "naive", false, 10, "'timeout' in final_close (mission/close: x)"),
      result("bone", "thesis", false, 40, "'timeout' in final_close (mission/close: y)"), result("bone", "naive", false, 12, "'timeout' in final_close (mission/close: z)"),
      result("bone", "naive", true, 14)};
  const Summary s = summarize(rs, {"thesis", "naive", "antipodal"});
  REQUIRE(s.per_object.size() == 4);  // antipodal ran nowhere
  REQUIRE(s.overall.size() == 2);
  CHECK(s.per_object[0].method == "thesis");
  CHECK(s.per_object[0].object == "fish");
  CHECK(s.per_object[0].successes == 2);
  CHECK(s.per_object[0].median_wall_s == Approx(25));
  const Tally& thesis = s.overall[0];
  CHECK(thesis.missions == 3);
  CHECK(thesis.successes == 2);
  CHECK(thesis.median_wall_s == Approx(30));
  CHECK(thesis.interval.low == Approx(wilson(2, 3).low));
  const Tally& naive = s.overall[1];
  CHECK(naive.missions == 3);
  CHECK(naive.successes == 1);
  CHECK(naive.failures.at("'timeout' in final_close") == 2);
  const std::string md = summary_markdown(s, {"thesis", "naive"});
  CHECK(md.find("| fish | 2/2 [") != std::string::npos);
  CHECK(md.find("| naive | 'timeout' in final_close | 2 |") != std::string::npos);
  const std::string csv = results_csv(rs);
  CHECK(std::count(csv.begin(), csv.end(), '\n') == 7);
  CHECK(csv.find(",cause,") != std::string::npos);
  CHECK(csv.find("\"'timeout' in final_close (mission/close: x)\"") == std::string::npos);  // no comma: unquoted
  const nlohmann::json j = results_json(rs, s);
  CHECK(j["missions"].size() == 6);
  CHECK(j["overall"][1]["failures"]["'timeout' in final_close"] == 2);
}
