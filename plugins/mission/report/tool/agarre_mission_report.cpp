// agarre-report (`agarre report`): the plots and the HTML page of a mission run (issue 8, "what a run
// leaves"), from the folder `agarre run TASK --out DIR` wrote (DIR/series.csv, DIR/report.json,
// the video if any). `agarre report DIR` runs this program.
//
//   agarre report DIR [--video FILE] [--image-size 640x480]
//
// Exit codes: 0 DIR/index.html was written; 1 it could not be written; 2 a bad command line, or
// a missing or malformed series or report (the message names the file and the line or key).
#include <cstdio>
#include <string>

#include <CLI/CLI.hpp>

#include "agarre/mission/report_writer.hpp"

int main(int argc, char** argv) {
  agarre::mission::ReportOptions options;
  std::string image_size = "640x480";
  CLI::App app{"agarre report (agarre-report): plots and an HTML page of a mission run folder (agarre run --out DIR)"};
  app.add_option("dir", options.dir, "The run's folder (series.csv, report.json, the video)")->required();
  app.add_option("--video", options.video, "The annotated video (default: DIR/mission.avi, else the first DIR/*.avi)");
  app.add_option("--image-size", image_size, "One camera image's size, WxH px (default 640x480: the simulated head)");
  app.add_option("--key-frame-height", options.key_frame_height, "Height of the key frames in the strip (px)")->check(CLI::Range(60, 2000));
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e) == 0 ? 0 : 2;
  }
  int w = 0, h = 0;
  char end = 0;
  if (std::sscanf(image_size.c_str(), "%dx%d%c", &w, &h, &end) != 2 || w <= 0 || h <= 0) {
    std::fprintf(stderr, "--image-size: expected WxH in pixels (e.g. 640x480), got '%s'\n", image_size.c_str());
    return 2;
  }
  options.image_size = {w, h};
  const auto result = agarre::mission::write_mission_report(options);
  if (!result.error.empty()) {
    std::fprintf(stderr, "agarre report: %s\n", result.error.c_str());
    return result.index_file.empty() ? 2 : 1;
  }
  for (const auto& n : result.notes) std::fprintf(stderr, "note: %s\n", n.c_str());
  std::printf("%s\n", result.index_file.c_str());
  return 0;
}
