// The example tasks of the vision package run end to end: make_stereo_sequence.xml writes a
// synthetic stereo sequence, perception_stereo_sequence.xml plays it through the perception
// of both cameras with active sensing and writes the annotated side-by-side video.
#include <catch2/catch.hpp>

#include <filesystem>
#include <fstream>
#include <optional>

#include <opencv2/videoio.hpp>

#include "test_support.hpp"

namespace {
namespace fs = std::filesystem;
using namespace agarre;

}  // namespace

TEST_CASE("the example tasks make a stereo sequence and write its annotated perception video", "[example]") {
  const fs::path dir = agarre::test::scratch_dir("example_tasks");
  const std::string left = (dir / "sequence/left").string(), right = (dir / "sequence/right").string();
  const RunResult made =
      agarre::test::run_source_task("make_stereo_sequence.xml", {{"left_files.folder", left}, {"right_files.folder", right}}, 20);
  REQUIRE(made.ok());
  CHECK(agarre::test::index_entries((fs::path(left) / "times.txt").string()) == 20);
  CHECK(agarre::test::index_entries((fs::path(right) / "times.txt").string()) == 20);

  const std::string video = (dir / "perception/stereo.avi").string();
  const RunResult seen = agarre::test::run_source_task("perception_stereo_sequence.xml", {{"camera.left", left},
                                                                     {"camera.right", right},
                                                                     {"recorder.folder", (dir / "perception/frames").string()},
                                                                     {"recorder.video", video},
                                                                     {"recorder.window", "off"}});
  REQUIRE(seen.ok());
  CHECK(seen.cycles == 20);
  CHECK(seen.stop_reason == "done signal from camera");
  // The object stays in view: no `lost` from either camera.
  for (const Signal& s : seen.signals) CHECK(s.name != "lost");
  CHECK(agarre::test::index_entries((dir / "perception/frames/times.txt").string()) == 20);
  cv::VideoCapture capture(video);
  REQUIRE(capture.isOpened());
  CHECK(capture.get(cv::CAP_PROP_FRAME_COUNT) == 20);
  cv::Mat frame;
  REQUIRE(capture.read(frame));
  CHECK(frame.cols == 640 + 640 + 8);  // both views and the gap between them
  CHECK(frame.rows == 480);
}
