#include "agarre/faults/fault_verdict.hpp"

#include <cmath>
#include <fstream>
#include <map>
#include <optional>
#include <sstream>
#include <vector>

#include <nlohmann/json.hpp>

namespace agarre::faults {
namespace fs = std::filesystem;

namespace {

std::vector<std::string> cells(const std::string& line) {
  std::vector<std::string> out;
  std::stringstream s(line);
  for (std::string c; std::getline(s, c, ',');) out.push_back(c);
  if (!line.empty() && line.back() == ',') out.emplace_back();
  return out;
}

// An empty cell is an absent value: NaN here, told apart from a written "nan" by `written`.
double number(const std::vector<std::string>& row, int column, bool* written = nullptr) {
  if (column < 0 || static_cast<std::size_t>(column) >= row.size() || row[column].empty()) {
    if (written) *written = false;
    return std::nan("");
  }
  if (written) *written = true;
  try {
    return std::stod(row[column]);
  } catch (const std::exception&) {
    return std::nan("");  // "nan", "inf" as written by the log
  }
}

using Rows = std::vector<std::vector<std::string>>;

// The tcp's displacement over the last 5 rows (tcp_0..2 columns), mm.
template <class At>
double last_motion_mm(const Rows& rows, const At& at) {
  if (rows.empty()) return 0.0;
  const auto& last = rows.back();
  const auto& before = rows[rows.size() >= 6 ? rows.size() - 6 : 0];
  double d2 = 0.0;
  for (const char* c : {"tcp_0", "tcp_1", "tcp_2"}) d2 += std::pow(number(last, at(c)) - number(before, at(c)), 2);
  return std::sqrt(d2) * 1e3;
}

// A csv_log file: its column index by name and its rows.
struct Csv {
  std::map<std::string, int> columns;
  Rows rows;
  int at(const char* name) const {
    auto it = columns.find(name);
    return it == columns.end() ? -1 : it->second;
  }
};

std::optional<Csv> read_csv(const fs::path& file) {
  std::ifstream in(file);
  std::string line;
  if (!in || !std::getline(in, line)) return std::nullopt;
  Csv c;
  const auto header = cells(line);
  for (std::size_t k = 0; k < header.size(); ++k) c.columns[header[k]] = static_cast<int>(k);
  while (std::getline(in, line))
    if (!line.empty()) c.rows.push_back(cells(line));
  return c;
}

}  // namespace

double truth_motion_mm(const fs::path& truth_csv) {
  const auto c = read_csv(truth_csv);
  if (!c) return -1.0;
  return last_motion_mm(c->rows, [&](const char* n) { return c->at(n); });
}

SeriesFacts read_series(const fs::path& csv, double fault_from_s) {
  SeriesFacts f;
  const auto c = read_csv(csv);
  if (!c || c->rows.empty()) return f;
  const Rows& rows = c->rows;
  const auto at = [&](const char* name) { return c->at(name); };
  f.read = true;
  const double table_z = number(rows.front(), at("object_2"));
  bool fault_seen = false;
  for (const auto& r : rows) {
    const double t = number(r, at("time_s"));
    if (t < fault_from_s - 1e-9) continue;
    if (!fault_seen) {
      fault_seen = true;
      f.held_at_fault = number(r, at("object_2")) - table_z > 0.02;
    }
    for (int k = 0; k < 6; ++k) {
      bool written = false;
      const double v = number(r, at(("velocity_" + std::to_string(k)).c_str()), &written);
      if (written && !std::isfinite(v)) f.non_finite_command = true;
    }
  }
  const auto& last = rows.back();
  f.arm_motion_last_mm = last_motion_mm(rows, at);
  f.object_height_end_mm = (number(last, at("object_2")) - table_z) * 1e3;
  f.held_at_end = f.object_height_end_mm > 20.0;
  return f;
}

FaultVerdict judge(const fs::path& report, const fs::path& series, double fault_from_s, bool commands_are_the_fault) {
  FaultVerdict v;
  std::ifstream in(report);
  if (!in) {
    v.outcome = "error: no report";
    v.summary = "no report.json (the run crashed or was killed)";
    return v;
  }
  try {
    const auto j = nlohmann::json::parse(in);
    v.outcome = j.value("outcome", std::string("(no sequencer)"));
    if (j.contains("sequencer")) {
      v.final_state = j["sequencer"].value("final_state", std::string());
      v.reason = j["sequencer"].value("reason", std::string());
    }
  } catch (const std::exception& e) {
    v.outcome = std::string("error: ") + e.what();
    v.summary = "report.json does not parse";
    return v;
  }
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
