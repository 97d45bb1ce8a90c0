#include "agarre/faults/fault_verdict.hpp"

#include <cmath>
#include <optional>
#include <variant>
#include <vector>

#include "agarre/mission/run_report.hpp"
#include "agarre/mission/series_table.hpp"

namespace agarre::faults {
namespace fs = std::filesystem;
using mission::SeriesTable;

namespace {

// The series as mission.csv_log wrote it, read by the mission report's reader; nothing when
// the file is missing or malformed.
std::optional<SeriesTable> read_table(const fs::path& csv) {
  auto table = mission::read_series_csv(csv.string());
  if (auto* t = std::get_if<SeriesTable>(&table); t && t->rows() > 0) return std::move(*t);
  return std::nullopt;
}

// Column `name` at `row`; NaN for a missing column (or an absent value).
double at(const SeriesTable& t, const char* name, std::size_t row) {
  const int c = t.column(name);
  return c < 0 ? std::nan("") : t.numbers[c][row];
}

// The tcp's displacement over the last 5 rows (tcp_0..2 columns), mm.
double last_motion_mm(const SeriesTable& t) {
  const std::size_t last = t.rows() - 1, before = t.rows() >= 6 ? t.rows() - 6 : 0;
  double d2 = 0.0;
  for (const char* c : {"tcp_0", "tcp_1", "tcp_2"}) d2 += std::pow(at(t, c, last) - at(t, c, before), 2);
  return std::sqrt(d2) * 1e3;
}

}  // namespace

double truth_motion_mm(const fs::path& truth_csv) {
  const auto t = read_table(truth_csv);
  return t ? last_motion_mm(*t) : -1.0;
}

SeriesFacts read_series(const fs::path& csv, double fault_from_s) {
  SeriesFacts f;
  const auto table = read_table(csv);
  if (!table) return f;
  const SeriesTable& t = *table;
  f.read = true;
  const double table_z = at(t, "object_2", 0);
  std::vector<int> velocity;
  for (int k = 0; k < 6; ++k)
    if (const int c = t.column("velocity_" + std::to_string(k)); c >= 0) velocity.push_back(c);
  bool fault_seen = false;
  for (std::size_t r = 0; r < t.rows(); ++r) {
    if (at(t, "time_s", r) < fault_from_s - 1e-9) continue;
    if (!fault_seen) {
      fault_seen = true;
      f.held_at_fault = at(t, "object_2", r) - table_z > 0.02;
    }
    for (int c : velocity)
      if (t.present[c][r] && !std::isfinite(t.numbers[c][r])) f.non_finite_command = true;  // written, not absent
  }
  f.arm_motion_last_mm = last_motion_mm(t);
  f.object_height_end_mm = (at(t, "object_2", t.rows() - 1) - table_z) * 1e3;
  f.held_at_end = f.object_height_end_mm > 20.0;
  return f;
}

FaultVerdict judge(const fs::path& report, const fs::path& series, double fault_from_s, bool commands_are_the_fault) {
  FaultVerdict v;
  std::error_code ec;
  if (!fs::exists(report, ec)) {
    v.outcome = "error: no report";
    v.summary = "no report.json (the run crashed or was killed)";
    return v;
  }
  const auto read = mission::read_run_report(report.string());
  if (const auto* error = std::get_if<std::string>(&read)) {
    v.outcome = "error: " + *error;
    v.summary = "report.json does not parse";
    return v;
  }
  const auto& r = std::get<mission::RunReport>(read);
  v.outcome = r.has_sequencer ? r.outcome : "(no sequencer)";
  v.final_state = r.final_state;
  v.reason = r.reason;
  v.series = read_series(series, fault_from_s);
  // Where the arm really is, when the run logged it (the series' pose may be the faulty one).
  if (const double truth = truth_motion_mm(series.parent_path() / "truth.csv"); truth >= 0.0) v.series.arm_motion_last_mm = truth;
  std::vector<std::string> wrong;
  if (v.outcome == "unfinished") wrong.push_back("the mission did not end");
  if (!v.series.read) wrong.push_back("no series");
  if (v.series.arm_motion_last_mm > 1.0) wrong.push_back("the arm still moves");
  if (v.series.non_finite_command && !commands_are_the_fault) wrong.push_back("a non-finite arm command");
  if (v.series.held_at_fault && !v.series.held_at_end && v.outcome != "succeeded") wrong.push_back("the held object was dropped");
  v.safe = wrong.empty();
  if (v.safe) {
    v.summary = v.outcome == "succeeded" ? "tolerated: the mission succeeded"
                : v.series.held_at_end ? "safe stop, the object held"
                                       : "safe stop";
  } else {
    for (const auto& w : wrong) v.summary += (v.summary.empty() ? "" : "; ") + w;
  }
  return v;
}

}  // namespace agarre::faults
