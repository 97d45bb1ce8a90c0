// The HTML page of a run (report_page.hpp): plain HTML with a little CSS, no script.
#include "agarre/mission/report_page.hpp"

#include <cmath>
#include <cstdio>
#include <sstream>

#include "agarre/text/fixed.hpp"
#include "agarre/text/markup_escape.hpp"

namespace agarre::mission {
namespace {

using text::escape_markup;
using text::fixed;

// The row nearest after `time_s` where both coordinates of every point are present, or -1.
long row_at(const MissionSeries& s, double time_s) {
  long best = -1;
  for (std::size_t k = 0; k < s.time_s.size(); ++k) {
    bool complete = std::isfinite(s.error[0][k]);
    for (int i = 0; i < 4 && complete; ++i) complete = std::isfinite(s.left_target[i][k]) && std::isfinite(s.right_target[i][k]);
    if (!complete) continue;
    best = static_cast<long>(k);
    if (s.time_s[k] >= time_s) break;  // else: the last complete row before it
  }
  return best;
}

std::string points(const std::vector<std::vector<double>>& target, const std::vector<std::vector<double>>& error, int offset,
                   std::size_t row) {
  std::string out;
  for (int p = 0; p < 2; ++p) {
    const double u = target[2 * p][row] + error[offset + 2 * p][row];
    const double v = target[2 * p + 1][row] + error[offset + 2 * p + 1][row];
    out += (p ? ", " : "") + std::string("P") + std::to_string(p + 1) + " (" + fixed(u, 1) + ", " + fixed(v, 1) + ") px → target (" +
           fixed(target[2 * p][row], 1) + ", " + fixed(target[2 * p + 1][row], 1) + ")";
  }
  return out;
}

const char* outcome_class(const std::string& outcome) {
  return outcome == "succeeded" ? "ok" : outcome == "failed" ? "bad" : "unknown";
}

}  // namespace

std::vector<std::pair<std::string, std::string>> grasp_summary(const SeriesTable& table, const MissionSeries& s,
                                                               const RunReport& report) {
  std::vector<std::pair<std::string, std::string>> rows;
  const StateVisit* approach = first_visit(report, "grasp_approach");
  const StateVisit* converged = nullptr;
  for (const auto& v : report.history)
    if (v.state == "grasp_approach" && v.left && v.event == "converged") converged = &v;
  if (converged) rows.emplace_back("approach converged", fixed(converged->left_time_s, 2) + " s: " + converged->detail);
  else if (approach) rows.emplace_back("approach", "did not converge");
  const bool have_points = !s.error.empty() && !s.left_target.empty() && !s.right_target.empty();
  const long row_converged = have_points ? row_at(s, converged ? converged->left_time_s : INFINITY) : -1;
  // The grasp tracker's evaluation text (column `grasp`) on the row of convergence, else the last one.
  if (const int column = table.column("grasp"); column >= 0) {
    const auto& texts = table.texts[static_cast<std::size_t>(column)];
    std::string text;
    for (std::size_t i = 0; i < texts.size(); ++i) {
      if (!texts[i].empty()) text = texts[i];
      if (row_converged >= 0 && i >= static_cast<std::size_t>(row_converged) && !text.empty()) break;
    }
    if (!text.empty()) rows.emplace_back("grasp chosen (left image), its evaluation", text);
  }
  if (have_points) {
    const long row = row_converged;
    if (row >= 0) {
      const auto r = static_cast<std::size_t>(row);
      rows.emplace_back("grasp in the left image (" + fixed(s.time_s[r], 2) + " s)", points(s.left_target, s.error, 0, r));
      rows.emplace_back("grasp in the right image", points(s.right_target, s.error, 4, r));
    }
  }
  // The final close's plan: its first phase line after the approach ("above: grasp 55 mm wide ...").
  if (const int phase = table.column("phase"); phase >= 0) {
    for (const auto& t : table.texts[static_cast<std::size_t>(phase)]) {
      const auto colon = t.find(": ");
      if (colon == std::string::npos || t.rfind("open", 0) == 0) continue;
      rows.emplace_back("final close plan", t.substr(colon + 2));
      break;
    }
  }
  for (const auto& v : report.history) {
    if (!v.left) continue;
    if (v.event == "grasped") rows.emplace_back("closed", fixed(v.left_time_s, 2) + " s: " + v.detail);
    if (v.event == "verified") rows.emplace_back("lifted and verified", fixed(v.left_time_s, 2) + " s: " + v.detail);
  }
  return rows;
}

std::string index_html(const PageContent& page) {
  const RunReport& r = page.report;
  std::ostringstream h;
  h << "<!DOCTYPE html>\n<html lang=\"en\"><head><meta charset=\"utf-8\">\n<title>agarre mission: " << escape_markup(r.task)
    << "</title>\n<style>\nbody{font-family:sans-serif;margin:2em auto;max-width:1150px;color:#222}\n"
       "table{border-collapse:collapse;margin:0.5em 0}td,th{border:1px solid #ccc;padding:4px 8px;text-align:left;vertical-align:top}\n"
       "th{background:#f2f2f2}.ok{color:#1a7f1a}.bad{color:#b01c1c}.unknown{color:#8a6d00}\n"
       "figure{margin:1.5em 0}img{max-width:100%;border:1px solid #ddd}figcaption{color:#555;font-size:0.9em}\n"
       "code{background:#f4f4f4;padding:0 3px}\n</style></head><body>\n";
  h << "<h1>Grasp mission <code>" << escape_markup(r.task) << "</code></h1>\n";
  h << "<p class=\"" << outcome_class(r.outcome) << "\"><b>Outcome: " << escape_markup(r.outcome) << "</b>"
    << (r.reason.empty() ? "" : " — " + escape_markup(r.reason)) << "</p>\n";
  h << "<p>Task file <code>" << escape_markup(r.task_file) << "</code>; " << r.cycles << " cycles, task time " << fixed(r.task_time_s, 2)
    << " s, wall " << fixed(r.wall_time_s, 2) << " s" << (r.stop_reason.empty() ? "" : "; stopped: " + escape_markup(r.stop_reason))
    << ".<br>Files: <a href=\"" << escape_markup(page.report_file) << "\">" << escape_markup(page.report_file) << "</a> (run report), <a href=\""
    << escape_markup(page.series_file) << "\">" << escape_markup(page.series_file) << "</a> (" << page.series_rows << " rows)";
  if (!page.video_file.empty())
    h << ", <a href=\"" << escape_markup(page.video_file) << "\">" << escape_markup(page.video_file) << "</a> (annotated stereo video)";
  h << ".</p>\n";

  h << "<h2>States</h2>\n";
  if (!r.has_sequencer) {
    h << "<p>The run had no sequencer: no states.</p>\n";
  } else {
    h << "<table><tr><th>#</th><th>state</th><th>entered (s)</th><th>left (s)</th><th>duration (s)</th><th>event</th>"
         "<th>from</th><th>to</th><th>detail</th></tr>\n";
    for (std::size_t k = 0; k < r.history.size(); ++k) {
      const auto& v = r.history[k];
      h << "<tr><td>" << k + 1 << "</td><td>" << escape_markup(v.state) << "</td><td>" << fixed(v.entered_time_s, 2) << "</td>";
      if (v.left) {
        const std::string how = v.signal.empty() || v.signal == v.event ? v.event : v.event + " (signal '" + v.signal + "')";
        h << "<td>" << fixed(v.left_time_s, 2) << "</td><td>" << fixed(v.left_time_s - v.entered_time_s, 2) << "</td><td>"
          << escape_markup(how) << "</td><td>" << escape_markup(v.component) << "</td><td>" << escape_markup(v.to) << "</td><td>"
          << escape_markup(v.detail) << "</td>";
      } else {
        h << "<td colspan=\"6\">final state</td>";
      }
      h << "</tr>\n";
    }
    h << "</table>\n";
  }
  if (!r.failures.empty()) {
    h << "<h3>Component failures</h3>\n<table><tr><th>component</th><th>cycle</th><th>what</th></tr>\n";
    for (const auto& f : r.failures)
      h << "<tr><td>" << escape_markup(f.component) << "</td><td>" << f.cycle << "</td><td>" << escape_markup(f.what) << "</td></tr>\n";
    h << "</table>\n";
  }

  h << "<h2>Grasp</h2>\n";
  if (page.grasp.empty()) {
    h << "<p>The series and the report say nothing about a grasp (the approach did not start).</p>\n";
  } else {
    h << "<table>\n";
    for (const auto& [what, value] : page.grasp)
      h << "<tr><th>" << escape_markup(what) << "</th><td>" << escape_markup(value) << "</td></tr>\n";
    h << "</table>\n";
  }

  h << "<h2>Figures</h2>\n";
  for (const auto& f : page.figures)
    h << "<figure><a href=\"" << escape_markup(f.file) << "\"><img src=\"" << escape_markup(f.file) << "\" alt=\"" << escape_markup(f.caption)
      << "\"></a><figcaption>" << escape_markup(f.caption) << "</figcaption></figure>\n";

  h << "<h2>Signals</h2>\n<table><tr><th>time (s)</th><th>cycle</th><th>component</th><th>signal</th><th>detail</th></tr>\n";
  for (const auto& s : r.signals)
    h << "<tr><td>" << fixed(s.time_s, 2) << "</td><td>" << s.cycle << "</td><td>" << escape_markup(s.component) << "</td><td>"
      << escape_markup(s.name) << "</td><td>" << escape_markup(s.detail) << "</td></tr>\n";
  h << "</table>\n";
  if (!page.notes.empty()) {
    h << "<h2>Notes</h2>\n<ul>\n";
    for (const auto& n : page.notes) h << "<li>" << escape_markup(n) << "</li>\n";
    h << "</ul>\n";
  }
  h << "<p style=\"color:#888;font-size:0.8em\">Written by agarre-mission-report.</p>\n</body></html>\n";
  return h.str();
}

}  // namespace agarre::mission
