// Reports, intervals and summaries of the grasp campaign (results.hpp).
#include "agarre/campaign/results.hpp"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <set>

#include "agarre/text/fixed.hpp"

namespace agarre::campaign {
namespace {

using text::fixed;

std::string percent(double x) { return fixed(100.0 * x, 0) + " %"; }

// CSV field: quoted when it holds a separator, a quote or a line break.
std::string field(const std::string& s) {
  if (s.find_first_of(",\"\n") == std::string::npos) return s;
  std::string q = "\"";
  for (char c : s) {
    if (c == '"') q += '"';
    q += c;
  }
  return q + "\"";
}

Tally tally(const std::string& method, const std::string& object, const std::vector<const MissionResult*>& rs) {
  Tally t;
  t.method = method;
  t.object = object;
  std::vector<double> wall;
  std::vector<double> sim;
  for (const MissionResult* r : rs) {
    ++t.missions;
    if (r->outcome == "succeeded") ++t.successes;
    else ++t.failures[reason_key(r->reason)];
    wall.push_back(r->wall_time_s);
    sim.push_back(r->sim_time_s);
  }
  t.interval = wilson(t.successes, t.missions);
  t.median_wall_s = median(wall);
  t.median_sim_s = median(sim);
  return t;
}

}  // namespace

void read_report(const nlohmann::json& report, MissionResult& out) {
  out.outcome = report.value("outcome", std::string("unfinished"));
  out.sim_time_s = report.value("task_time_s", 0.0);
  out.failed_state.clear();
  out.cause.clear();
  const auto seq = report.find("sequencer");
  if (seq == report.end() || !seq->is_object()) {
    out.reason = report.value("stop_reason", std::string("no sequencer in the report"));
    return;
  }
  out.reason = seq->value("reason", std::string());
  if (out.outcome == "succeeded") return;
  // The state the mission gave up in: the one left for safe_stop (or the last one entered).
  const auto history = seq->find("history");
  if (history == seq->end() || !history->is_array()) return;
  bool stopped = false;
  for (const auto& visit : *history) {
    const std::string state = visit.value("state", std::string());
    const std::string to = visit.value("to", std::string());
    if (!stopped && (to == "safe_stop" || to == "reopen" || to == "re_acquire" || to == "re_position"))
    {
      const std::string detail = visit.value("detail", std::string());
      out.cause += (out.cause.empty() ? "" : "; ") + visit.value("event", std::string()) + (detail.empty() ? "" : ": " + detail);
    }
    if (stopped) continue;
    if (to == "safe_stop") {
      out.failed_state = state;
      stopped = true;
    } else if (state != "safe_stop" && state != "failed") {
      out.failed_state = state;
    }
  }
}

std::string reason_key(const std::string& reason) {
  if (reason.empty() || reason.front() != '\'') return reason;
  // The host appends " (<component path>: <detail>)"; the machine's own "(max_retries = 2)" stays.
  for (auto at = reason.find(" ("); at != std::string::npos; at = reason.find(" (", at + 1)) {
    std::size_t k = at + 2;
    while (k < reason.size() && (std::isalnum(static_cast<unsigned char>(reason[k])) || reason[k] == '_' || reason[k] == '/')) ++k;
    if (k > at + 2 && k < reason.size() && reason[k] == ':') return reason.substr(0, at);
  }
  return reason;
}

Interval wilson(int successes, int n, double z) {
  if (n <= 0) return {};
  const double p = static_cast<double>(successes) / n;
  const double z2 = z * z;
  const double centre = (p + z2 / (2.0 * n)) / (1.0 + z2 / n);
  const double half = z / (1.0 + z2 / n) * std::sqrt(p * (1.0 - p) / n + z2 / (4.0 * n * n));
  return {std::max(0.0, centre - half), std::min(1.0, centre + half)};
}

double median(std::vector<double> values) {
  if (values.empty()) return 0.0;
  std::sort(values.begin(), values.end());
  const std::size_t n = values.size();
  return n % 2 == 1 ? values[n / 2] : 0.5 * (values[n / 2 - 1] + values[n / 2]);
}

Summary summarize(const std::vector<MissionResult>& results, const std::vector<std::string>& methods) {
  Summary s;
  std::vector<std::string> objects;
  std::set<std::string> seen;
  for (const MissionResult& r : results)
    if (seen.insert(r.mission.object).second) objects.push_back(r.mission.object);
  for (const std::string& method : methods) {
    std::vector<const MissionResult*> all;
    for (const std::string& object : objects) {
      std::vector<const MissionResult*> these;
      for (const MissionResult& r : results)
        if (r.mission.method == method && r.mission.object == object) these.push_back(&r);
      if (these.empty()) continue;
      all.insert(all.end(), these.begin(), these.end());
      s.per_object.push_back(tally(method, object, these));
    }
    if (!all.empty()) s.overall.push_back(tally(method, "all", all));
  }
  return s;
}

std::string results_csv(const std::vector<MissionResult>& results) {
  std::string out =
      "mission,object,pose,variant,method,seed,x_m,y_m,yaw_rad,friction,outcome,failed_state,reason,cause,sim_time_s,wall_time_s,exit_code\n";
  for (const MissionResult& r : results) {
    const Mission& m = r.mission;
    out += field(m.id()) + ',' + field(m.object) + ',' + std::to_string(m.pose) + ',' + std::to_string(m.variant) + ',' +
           field(m.method) + ',' + std::to_string(m.seed) + ',' + fixed(m.placement.x_m, 4) + ',' + fixed(m.placement.y_m, 4) +
           ',' + fixed(m.placement.yaw_rad, 4) + ',' + (m.friction ? fixed(*m.friction, 3) : std::string()) + ',' +
           field(r.outcome) + ',' + field(r.failed_state) + ',' + field(r.reason) + ',' + field(r.cause) + ',' + fixed(r.sim_time_s, 2) + ',' +
           fixed(r.wall_time_s, 2) + ',' + std::to_string(r.exit_code) + '\n';
  }
  return out;
}

nlohmann::json results_json(const std::vector<MissionResult>& results, const Summary& summary) {
  nlohmann::json j;
  j["missions"] = nlohmann::json::array();
  for (const MissionResult& r : results) {
    const Mission& m = r.mission;
    nlohmann::json e{{"mission", m.id()},        {"object", m.object},       {"pose", m.pose},
                     {"variant", m.variant},     {"method", m.method},       {"seed", m.seed},
                     {"x_m", m.placement.x_m},   {"y_m", m.placement.y_m},   {"yaw_rad", m.placement.yaw_rad},
                     {"outcome", r.outcome},     {"reason", r.reason},       {"failed_state", r.failed_state}, {"cause", r.cause},
                     {"sim_time_s", r.sim_time_s}, {"wall_time_s", r.wall_time_s}, {"exit_code", r.exit_code}};
    if (m.friction) e["friction"] = *m.friction;
    j["missions"].push_back(std::move(e));
  }
  const auto tallies = [](const std::vector<Tally>& ts) {
    nlohmann::json a = nlohmann::json::array();
    for (const Tally& t : ts)
      a.push_back({{"method", t.method},
                   {"object", t.object},
                   {"missions", t.missions},
                   {"successes", t.successes},
                   {"rate", t.missions > 0 ? static_cast<double>(t.successes) / t.missions : 0.0},
                   {"wilson95", {t.interval.low, t.interval.high}},
                   {"failures", t.failures},
                   {"median_wall_s", t.median_wall_s},
                   {"median_sim_s", t.median_sim_s}});
    return a;
  };
  j["per_object"] = tallies(summary.per_object);
  j["overall"] = tallies(summary.overall);
  return j;
}

std::string summary_markdown(const Summary& summary, const std::vector<std::string>& methods) {
  std::vector<std::string> objects;
  std::set<std::string> seen;
  for (const Tally& t : summary.per_object)
    if (seen.insert(t.object).second) objects.push_back(t.object);
  const auto find = [&summary](const std::string& method, const std::string& object) -> const Tally* {
    for (const Tally& t : summary.per_object)
      if (t.method == method && t.object == object) return &t;
    return nullptr;
  };
  const auto cell = [](const Tally& t) {
    return std::to_string(t.successes) + "/" + std::to_string(t.missions) + " [" + percent(t.interval.low) + ", " +
           percent(t.interval.high) + "]";
  };
  std::string out = "## Success rate (95 % Wilson interval)\n\n| method | missions | succeeded | rate | 95 % interval | median wall s | median task s |\n|---|---|---|---|---|---|---|\n";
  for (const Tally& t : summary.overall)
    out += "| " + t.method + " | " + std::to_string(t.missions) + " | " + std::to_string(t.successes) + " | " +
           percent(t.missions > 0 ? static_cast<double>(t.successes) / t.missions : 0.0) + " | " + percent(t.interval.low) + " – " +
           percent(t.interval.high) + " | " + fixed(t.median_wall_s, 1) + " | " + fixed(t.median_sim_s, 1) + " |\n";
  out += "\n## Per object (succeeded/missions [95 % interval])\n\n| object |";
  for (const std::string& m : methods) out += " " + m + " |";
  out += "\n|---|";
  for (std::size_t k = 0; k < methods.size(); ++k) out += "---|";
  out += "\n";
  for (const std::string& o : objects) {
    out += "| " + o + " |";
    for (const std::string& m : methods) {
      const Tally* t = find(m, o);
      out += ' ';
      out += t ? cell(*t) : std::string("–");
      out += " |";
    }
    out += "\n";
  }
  out += "\n## Failure reasons\n\n| method | reason | missions |\n|---|---|---|\n";
  for (const Tally& t : summary.overall)
    for (const auto& [reason, count] : t.failures) out += "| " + t.method + " | " + reason + " | " + std::to_string(count) + " |\n";
  return out;
}

}  // namespace agarre::campaign
