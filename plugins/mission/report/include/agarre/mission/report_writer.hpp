// The report of a mission run folder (issue 8, "what a run leaves"): reads DIR/series.csv and
// DIR/report.json (what `agarre run --out DIR` leaves), writes the figures to DIR/plots/ and the
// page DIR/index.html. What agarre-mission-report (and `agarre report DIR`) runs.
#pragma once

#include <string>
#include <vector>

#include <opencv2/core.hpp>

namespace agarre::mission {

struct ReportOptions {
  std::string dir;
  std::string video;                 // empty: DIR/mission.avi, else the first DIR/*.avi, else none
  cv::Size image_size{640, 480};     // of one camera image (the simulated head's)
  int key_frame_height = 240;
};

struct ReportResult {
  std::string error;                 // non-empty: nothing usable was written (a file:line sentence)
  std::string index_file;
  std::vector<std::string> written;  // every file written
  std::vector<std::string> notes;    // what could not be shown, and why
};

ReportResult write_mission_report(const ReportOptions& options);

}  // namespace agarre::mission
