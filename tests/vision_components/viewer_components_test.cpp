// The viewer components in a task (thesis §6.6): a synthetic stereo pair annotated, composed
// side by side and written to PNG files, times.txt and a video; and their bad parameters.
#include <catch2/catch.hpp>

#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include <opencv2/imgcodecs.hpp>
#include <opencv2/videoio.hpp>

#include "test_support.hpp"

namespace {
using namespace agarre;
using namespace agarre::test;

std::string viewer_task(const std::string& writer_params, int cycles = 12) {
  return R"(<task name="viewers">
    <clock mode="free" period="0.1"/>
    <run cycles=")" + std::to_string(cycles) + R"("/>
    <component id="left" type="demo.image_source">
      <param name="width" value="160"/><param name="height" value="120"/><param name="radius" value="15"/>
    </component>
    <component id="right" type="demo.image_source">
      <param name="width" value="160"/><param name="height" value="120"/><param name="radius" value="15"/>
      <param name="camera" value="right"/>
    </component>
    <component id="annotate_left" type="vision.annotate_objects"/>
    <component id="annotate_right" type="vision.annotate_objects">
      <param name="caption" value="false"/>
    </component>
    <component id="pair" type="vision.side_by_side"><param name="gap_px" value="6"/></component>
    <component id="writer" type="vision.frame_writer">)" + writer_params + R"(</component>
    <connect from="left.image" to="annotate_left.image"/>
    <connect from="right.image" to="annotate_right.image"/>
    <connect from="annotate_left.image" to="pair.left"/>
    <connect from="annotate_right.image" to="pair.right"/>
    <connect from="pair.image" to="writer.image"/>
  </task>)";
}

std::string param(const std::string& name, const std::string& value) {
  return "<param name=\"" + name + "\" value=\"" + value + "\"/>";
}

}  // namespace

TEST_CASE("a stereo viewer chain writes every n-th composite frame to PNGs, times.txt and a video", "[viewers]") {
  const std::string dir = scratch_dir("viewer_chain");
  const std::string frames = dir + "/frames";
  const std::string video = dir + "/pair.avi";
  auto loaded = load_text(viewer_task(param("folder", frames) + param("video", video) + param("every", "2") +
                                      param("fps", "5") + param("window", "off")));
  INFO(loaded.errors());
  REQUIRE(loaded.task);
  Executor executor(*loaded.task);
  const RunResult result = executor.run();
  CHECK(result.ok());
  CHECK(result.cycles == 12);

  std::ifstream index(frames + "/times.txt");
  REQUIRE(index);
  std::vector<std::string> lines;
  for (std::string line; std::getline(index, line);)
    if (!line.empty() && line[0] != '#') lines.push_back(line);
  REQUIRE(lines.size() == 6);  // cycles 0, 2, ..., 10
  CHECK(lines[0] == "frame_000000.png 0.000000");
  CHECK(lines[5] == "frame_000005.png 1.000000");

  const cv::Mat frame = cv::imread(frames + "/frame_000005.png", cv::IMREAD_UNCHANGED);
  REQUIRE(frame.type() == CV_8UC3);
  CHECK(frame.size() == cv::Size(2 * 160 + 6, 120));
  CHECK(frame.at<cv::Vec3b>(1, 1)[0] < 40);                       // the left view's caption band
  CHECK(frame.at<cv::Vec3b>(1, 167) == cv::Vec3b(40, 40, 40));    // the right view has none
  CHECK(frame.at<cv::Vec3b>(60, 162) == cv::Vec3b(64, 64, 64));   // the gap
  CHECK_FALSE(std::filesystem::exists(frames + "/frame_000006.png"));

  cv::VideoCapture capture(video);
  REQUIRE(capture.isOpened());
  int n = 0;
  for (cv::Mat image; capture.read(image); ++n) CHECK(image.size() == cv::Size(326, 120));
  CHECK(n == 6);
}

TEST_CASE("frame_writer refuses unusable paths and an empty job, naming the parameter", "[viewers][bad input]") {
  const std::string dir = scratch_dir("viewer_bad");
  SECTION("a folder that cannot be created") {
    const std::string file = write_file(dir + "/a_file", "x");
    auto loaded = load_text(viewer_task(param("folder", file + "/frames")));
    CHECK_FALSE(loaded.task);
    CHECK_THAT(loaded.errors(), Catch::Contains("component 'writer' (vision.frame_writer) refused its configuration: "
                                                "parameter 'folder': cannot create the frame folder '" + file + "/frames'"));
  }
  SECTION("a video with an extension that names no codec") {
    auto loaded = load_text(viewer_task(param("video", dir + "/pair.xyz")));
    CHECK_FALSE(loaded.task);
    CHECK_THAT(loaded.errors(), Catch::Contains("parameter 'video': '" + dir +
                                                "/pair.xyz' has the extension '.xyz': use .avi (MJPG) or .mp4 (mp4v)"));
  }
  SECTION("nothing to write") {
    auto loaded = load_text(viewer_task(param("window", "off")));
    CHECK_FALSE(loaded.task);
    CHECK_THAT(loaded.errors(), Catch::Contains("nothing to write: parameters 'folder' and 'video' are empty"));
  }
  SECTION("a window mode that does not exist") {
    auto loaded = load_text(viewer_task(param("window", "maybe")));
    CHECK_FALSE(loaded.task);
    CHECK_THAT(loaded.errors(), Catch::Contains("window"));
  }
}

TEST_CASE("side_by_side passes the left view alone when the right one is not connected", "[viewers]") {
  const std::string dir = scratch_dir("viewer_left_only");
  auto loaded = load_text(R"(<task name="left_only">
    <clock mode="free" period="0.1"/>
    <run cycles="3"/>
    <component id="left" type="demo.image_source">
      <param name="width" value="96"/><param name="height" value="64"/><param name="radius" value="10"/>
    </component>
    <component id="pair" type="vision.side_by_side"/>
    <component id="writer" type="vision.frame_writer">)" +
                          param("folder", dir) + param("window", "off") + R"(</component>
    <connect from="left.image" to="pair.left"/>
    <connect from="pair.image" to="writer.image"/>
  </task>)");
  INFO(loaded.errors());
  REQUIRE(loaded.task);
  Executor executor(*loaded.task);
  CHECK(executor.run().ok());
  const cv::Mat frame = cv::imread(dir + "/frame_000002.png", cv::IMREAD_UNCHANGED);
  REQUIRE(frame.type() == CV_8UC1);  // grey in, grey out: nothing was annotated
  CHECK(frame.size() == cv::Size(96, 64));
}
