// The HTML page of a mission run (issue 8, "what a run leaves"): the outcome and its reason, the
// states with their times and events, the grasp chosen, the figures and the video, in one
// self-contained index.html beside the files it shows.
#pragma once

#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "agarre/mission/mission_figures.hpp"
#include "agarre/mission/run_report.hpp"
#include "agarre/mission/series_table.hpp"

namespace agarre::mission {

struct PageFigure {
  std::string file;  // relative to the page
  std::string caption;
};

struct PageContent {
  RunReport report;
  std::string series_file, report_file, video_file;  // relative to the page; video may be empty
  std::size_t series_rows = 0;
  std::vector<PageFigure> figures;
  std::vector<std::pair<std::string, std::string>> grasp;  // what, value
  std::vector<std::string> notes;                          // what is missing, and why
};

// What the series and the report say about the grasp: points and targets at convergence, the
// final close's plan, the close and the lift.
std::vector<std::pair<std::string, std::string>> grasp_summary(const SeriesTable& table, const MissionSeries& series,
                                                               const RunReport& report);

std::string index_html(const PageContent& page);

}  // namespace agarre::mission
