// The example task of the tracking package end to end: make_stereo_sequence.xml writes the
// synthetic stereo sequence, grasp_tracking_sequence.xml tracks the plate's grasp on the left,
// translates it to the right and writes the annotated side-by-side video.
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

TEST_CASE("the example task tracks the grasp on a stereo sequence and writes its video", "[example]") {
  const fs::path dir = agarre::test::scratch_dir("tracking_example_task");
  const std::string left = (dir / "sequence/left").string(), right = (dir / "sequence/right").string();
  const RunResult made =
      agarre::test::run_source_task("make_stereo_sequence.xml", {{"left_files.folder", left}, {"right_files.folder", right}}, 20);
  REQUIRE(made.ok());

  const std::string video = (dir / "tracking/tracking.avi").string();
  const RunResult run = agarre::test::run_source_task("grasp_tracking_sequence.xml", {{"camera.left", left},
                                                                {"camera.right", right},
                                                                {"recorder.folder", (dir / "tracking/frames").string()},
                                                                {"recorder.video", video},
                                                                {"recorder.window", "off"}});
  REQUIRE(run.ok());
  CHECK(run.cycles == 20);
  CHECK(run.stop_reason == "done signal from camera");
  for (const Signal& s : run.signals) CHECK(s.name != "lost");  // the grasp is kept all along
  CHECK(agarre::test::index_entries((dir / "tracking/frames/times.txt").string()) == 20);
  cv::VideoCapture capture(video);
  REQUIRE(capture.isOpened());
  CHECK(capture.get(cv::CAP_PROP_FRAME_COUNT) == 20);
}
