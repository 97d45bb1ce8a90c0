// agarre-landmark (thesis §6.4.5, algorithm 6.1) on template images rendered with the simulated
// head's camera model and written as PNG files: the landmark file it writes reads back with the
// template's projected side, and control.target_generator accepts it; bad command lines, missing
// images, images without a template and unwritable outputs give the documented exit codes and
// messages naming the files.
#include <catch2/catch.hpp>

#include <sys/wait.h>

#include <cmath>
#include <cstdlib>
#include <fstream>
#include <numbers>
#include <sstream>
#include <string>

#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "agarre/control/landmark_file.hpp"
#include "agarre/vision/projection.hpp"
#include "control_fixture.hpp"

using namespace agarre;
using namespace agarre::control;
using Catch::Matchers::Contains;

namespace {

struct Run {
  int exit_code = -1;
  std::string output;  // stdout and stderr
};

Run run_tool(const std::string& arguments, const std::string& dir) {
  const std::string log = dir + "/tool.log";
  std::string command = "'" AGARRE_LANDMARK_TOOL "' ";
  command += arguments;
  command += " > '";
  command += log;
  command += "' 2>&1";
  const int status = std::system(command.c_str());
  Run r;
  r.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  std::ifstream in(log);
  std::ostringstream text;
  text << in.rdbuf();
  r.output = text.str();
  return r;
}

double distance(const vision::Pixel& a, const vision::Pixel& b) { return std::hypot(a.u_px - b.u_px, a.v_px - b.v_px); }

}  // namespace

TEST_CASE("agarre-landmark writes the landmark file of rendered template images", "[landmark_tool]") {
  const std::string dir = agarre::test::scratch_dir("control_components_landmark_tool");
  const double angle = 6.0;
  const std::vector<Eigen::Vector3d> corners = testing::template_corners(angle);
  REQUIRE(cv::imwrite(dir + "/left.png", testing::render_template(corners, vision::CameraSide::left)));
  REQUIRE(cv::imwrite(dir + "/right.png", testing::render_template(corners, vision::CameraSide::right)));
  const std::string out = dir + "/landmark.xml";
  const Run r =
      run_tool("--left '" + dir + "/left.png' --right '" + dir + "/right.png' --border bottom -o '" + out + "'", dir);
  INFO(r.output);
  REQUIRE(r.exit_code == 0);
  CHECK_THAT(r.output, Contains("written to " + out) && Contains("40.0 mm long"));

  const LandmarkRead read = read_landmark_file(out);
  INFO((read.errors.empty() ? std::string() : read.errors.front()));
  REQUIRE(read.ok());
  const LandmarkImage expected = testing::landmark_image(corners[0], corners[1]);
  CHECK(read.landmark->finger_border == ImageBorder::bottom);
  for (std::size_t k = 0; k < 2; ++k) {
    CHECK(distance(read.landmark->left[k], expected.left[k]) < 0.75);
    CHECK(distance(read.landmark->right[k], expected.right[k]) < 0.75);
  }
  // The file is what the target generator takes, with the same calibration.
  CHECK(agarre::control::test::refusal("control.target_generator", {{"landmark", out}}).empty());

  SECTION("with an explicit calibration file and another border") {
    const std::string top = dir + "/top.xml";
    const Run t =
        run_tool("--left '" + dir + "/left.png' --right '" + dir + "/right.png' --border top --calibration '" +
                     std::string(AGARRE_SIM_STEREO_HEAD_CALIBRATION) + "' -o '" + top + "'",
                 dir);
    INFO(t.output);
    REQUIRE(t.exit_code == 0);
    const LandmarkRead other = read_landmark_file(top);
    REQUIRE(other.ok());
    CHECK(other.landmark->finger_border == ImageBorder::top);
    const LandmarkImage top_side = testing::landmark_image(corners[3], corners[2], ImageBorder::top);
    for (std::size_t k = 0; k < 2; ++k) CHECK(distance(other.landmark->left[k], top_side.left[k]) < 0.75);
  }
}

TEST_CASE("agarre-landmark refuses bad input with exit codes 1 and 2, naming the files", "[landmark_tool]") {
  const std::string dir = agarre::test::scratch_dir("control_components_landmark_tool_errors");
  const std::vector<Eigen::Vector3d> corners = testing::template_corners(0.0);
  const std::string left = dir + "/left.png", right = dir + "/right.png", blank = dir + "/blank.png";
  REQUIRE(cv::imwrite(left, testing::render_template(corners, vision::CameraSide::left)));
  REQUIRE(cv::imwrite(right, testing::render_template(corners, vision::CameraSide::right)));
  REQUIRE(cv::imwrite(blank, cv::Mat(480, 640, CV_8UC1, cv::Scalar(210))));
  const std::string pair = "--left '" + left + "' --right '" + right + "' ";

  Run r =
      run_tool("--left '" + left + "' --right '" + dir + "/missing.png' --border bottom -o '" + dir + "/x.xml'", dir);
  CHECK(r.exit_code == 2);
  CHECK_THAT(r.output, Contains("--right '" + dir + "/missing.png': no such file"));

  const std::string text = agarre::test::write_file(dir + "/notes.png", "not an image\n");
  r = run_tool("--left '" + text + "' --right '" + right + "' --border bottom -o '" + dir + "/x.xml'", dir);
  CHECK(r.exit_code == 2);
  CHECK_THAT(r.output, Contains("--left '" + text + "' is not an image OpenCV can decode"));

  r = run_tool(pair + "--border middle -o '" + dir + "/x.xml'", dir);
  CHECK(r.exit_code == 2);
  CHECK_THAT(r.output, Contains("--border"));

  r = run_tool(pair + "--border bottom", dir);  // no -o
  CHECK(r.exit_code == 2);
  CHECK_THAT(r.output, Contains("--output"));

  r = run_tool(pair + "--border bottom --calibration '" + dir + "/nohead.xml' -o '" + dir + "/x.xml'", dir);
  CHECK(r.exit_code == 2);
  CHECK_THAT(r.output, Contains("--calibration") && Contains(dir + "/nohead.xml"));

  r = run_tool("--left '" + blank + "' --right '" + right + "' --border bottom -o '" + dir + "/x.xml'", dir);
  CHECK(r.exit_code == 1);
  CHECK_THAT(r.output, Contains("no landmark learnt from --left '" + blank + "'") && Contains("left image"));

  r = run_tool(pair + "--border bottom -o '" + dir + "/no/such/folder/x.xml'", dir);
  CHECK(r.exit_code == 1);
  CHECK_THAT(r.output, Contains("-o '" + dir + "/no/such/folder/x.xml'"));

  r = run_tool("--help", dir);
  CHECK(r.exit_code == 0);
  CHECK_THAT(r.output, Contains("--border"));
}
