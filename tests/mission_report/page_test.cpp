// The HTML page and the whole writer (report_page.hpp, report_writer.hpp) on a synthetic run
// folder, and the command's exit codes and messages on missing and malformed files.
#include <catch2/catch.hpp>
#include <nlohmann/json.hpp>

#include <array>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <regex>
#include <set>
#include <sstream>

#include <opencv2/imgcodecs.hpp>
#include <opencv2/videoio.hpp>

#include "agarre/mission/report_page.hpp"
#include "agarre/mission/report_writer.hpp"
#include "synthetic_run.hpp"

using namespace agarre::mission;
namespace fs = std::filesystem;

namespace {

std::string read(const std::string& file) {
  std::ifstream in(file);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

struct Command {
  int code = -1;
  std::string output;
};

Command run_tool(const std::string& args) {
  Command c;
  const std::string line = std::string(AGARRE_MISSION_REPORT_TOOL) + " " + args + " 2>&1";
  FILE* pipe = ::popen(line.c_str(), "r");
  if (!pipe) return c;
  std::array<char, 512> buffer{};
  while (std::fgets(buffer.data(), buffer.size(), pipe)) c.output += buffer.data();
  const int status = ::pclose(pipe);
  c.code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  return c;
}

}  // namespace

TEST_CASE("the writer makes the figures and a page that references every one of them") {
  const std::string dir = test::synthetic_run_folder("complete");
  // A small video: its frames are the key frames.
  {
    cv::VideoWriter video((fs::path(dir) / "mission.avi").string(), cv::VideoWriter::fourcc('M', 'J', 'P', 'G'), 25, {160, 60});
    REQUIRE(video.isOpened());
    for (int k = 0; k < 100; ++k) video.write(cv::Mat(60, 160, CV_8UC3, cv::Scalar(2 * k, 100, 50)));
  }
  const ReportResult r = write_mission_report({dir, "", {640, 480}, 60});
  REQUIRE(r.error.empty());
  CHECK(r.index_file == (fs::path(dir) / "index.html").string());
  const std::string html = read(r.index_file);
  std::set<std::string> referenced;
  const std::regex src("src=\"([^\"]+)\"");
  for (auto it = std::sregex_iterator(html.begin(), html.end(), src); it != std::sregex_iterator(); ++it) referenced.insert((*it)[1]);
  for (const char* name : {"velocity_screw.png", "image_trajectories.png", "grasp_error.png", "height_forces.png", "key_frames.png"}) {
    const std::string rel = std::string("plots/") + name;
    CHECK(referenced.count(rel) == 1);
    const cv::Mat image = cv::imread((fs::path(dir) / rel).string());
    CHECK_FALSE(image.empty());
  }
  for (const auto& rel : referenced) CHECK(fs::is_regular_file(fs::path(dir) / rel));
  for (const char* name : {"frame_first.png", "frame_converged.png", "frame_grasped.png", "frame_lifted.png"})
    CHECK(fs::is_regular_file(fs::path(dir) / "plots" / name));
  // The states, the outcome, the grasp, escaped details.
  CHECK(html.find("Outcome: succeeded</b> — object lifted and verified") != std::string::npos);
  for (const char* state : {"pre_position", "grasp_approach", "final_close", "lift_verify"}) CHECK(html.find(state) != std::string::npos);
  CHECK(html.find("&#39;") == std::string::npos);
  CHECK(html.find("lifted &lt;100 mm&gt; &amp; held") != std::string::npos);
  CHECK(html.find("grasp in the left image") != std::string::npos);
  CHECK(html.find("final close plan</th><td>grasp 55 mm wide") != std::string::npos);
  CHECK(html.find("href=\"mission.avi\"") != std::string::npos);
  CHECK(html.find("its evaluation</th><td>squeezing, quality 0.209, 0/5 fail") != std::string::npos);
  // The same in JSON: outcome, states with their events, the grasp and its evaluation.
  const auto summary = nlohmann::json::parse(read((fs::path(dir) / "mission_summary.json").string()));
  CHECK(summary["outcome"] == "succeeded");
  CHECK(summary["reason"] == "object lifted and verified");
  REQUIRE(summary["states"].size() >= 4);
  CHECK(summary["states"][0]["state"] == "pre_position");
  CHECK(summary["states"][0]["event"] == "positioned");
  CHECK(summary["grasp"]["grasp chosen (left image), its evaluation"] ==
        "squeezing, quality 0.209, 0/5 fail; g 0.6 px, opening 69.5 px");
}

TEST_CASE("without a video the page says so and shows the plots") {
  const std::string dir = test::synthetic_run_folder("no_video");
  const ReportResult r = write_mission_report({dir, "", {640, 480}, 60});
  REQUIRE(r.error.empty());
  const std::string html = read(r.index_file);
  CHECK(html.find("key_frames.png") == std::string::npos);
  CHECK(html.find("no video") != std::string::npos);
  CHECK(html.find("plots/velocity_screw.png") != std::string::npos);
}

TEST_CASE("a missing or malformed file is an error naming it, and nothing is written") {
  const std::string dir = test::synthetic_run_folder("no_report", false);
  ReportResult r = write_mission_report({dir, "", {640, 480}, 60});
  CHECK(r.error.rfind((fs::path(dir) / "report.json").string() + ": cannot open", 0) == 0);
  CHECK_FALSE(fs::exists(fs::path(dir) / "index.html"));

  const std::string bad = test::synthetic_run_folder("bad_series");
  test::write_text((fs::path(bad) / "series.csv").string(), "cycle,time_s,x\n0,0,1\n1,0.04,nope\n");
  r = write_mission_report({bad, "", {640, 480}, 60});
  CHECK(r.error == (fs::path(bad) / "series.csv").string() + ":3: column 'x': 'nope' is not a number (text cells are quoted)");

  r = write_mission_report({"/nonexistent/run", "", {640, 480}, 60});
  CHECK(r.error.rfind("/nonexistent/run: no such folder", 0) == 0);
}

TEST_CASE("the command prints the page, or the error with exit code 2") {
  const std::string dir = test::synthetic_run_folder("command");
  Command c = run_tool(dir);
  CHECK(c.code == 0);
  CHECK(c.output.find((fs::path(dir) / "index.html").string()) != std::string::npos);

  test::write_text((fs::path(dir) / "report.json").string(), "{\n\"task\": \"t\",\n\"cycles\": }\n");
  c = run_tool(dir);
  CHECK(c.code == 2);
  CHECK(c.output.find((fs::path(dir) / "report.json").string() + ":3: not valid JSON") != std::string::npos);

  c = run_tool(dir + " --image-size 640by480");
  CHECK(c.code == 2);
  CHECK(c.output.find("--image-size: expected WxH") != std::string::npos);
}
