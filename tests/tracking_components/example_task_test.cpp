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

RunResult run_task(const std::string& file, const std::vector<ParamOverride>& overrides,
                   std::optional<std::uint64_t> cycles = std::nullopt) {
  auto loaded = agarre::test::load_file(agarre::test::source_dir() + "/tasks/" + file, overrides);
  INFO(loaded.errors());
  REQUIRE(loaded.task);
  if (cycles) loaded.task->settings().cycles = cycles;
  Executor ex(*loaded.task);
  return ex.run();
}

std::size_t lines_of(const fs::path& file) {
  std::ifstream in(file);
  std::size_t n = 0;
  for (std::string line; std::getline(in, line);) n += !line.empty() && line[0] != '#';
  return n;
}

}  // namespace

TEST_CASE("the example task tracks the grasp on a stereo sequence and writes its video", "[example]") {
  const fs::path dir = agarre::test::scratch_dir("tracking_example_task");
  const std::string left = (dir / "sequence/left").string(), right = (dir / "sequence/right").string();
  const RunResult made =
      run_task("make_stereo_sequence.xml", {{"left_files.folder", left}, {"right_files.folder", right}}, 20);
  REQUIRE(made.ok());

  const std::string video = (dir / "tracking/tracking.avi").string();
  const RunResult run = run_task("grasp_tracking_sequence.xml", {{"camera.left", left},
                                                                {"camera.right", right},
                                                                {"recorder.folder", (dir / "tracking/frames").string()},
                                                                {"recorder.video", video},
                                                                {"recorder.window", "off"}});
  REQUIRE(run.ok());
  CHECK(run.cycles == 20);
  CHECK(run.stop_reason == "done signal from camera");
  for (const Signal& s : run.signals) CHECK(s.name != "lost");  // the grasp is kept all along
  CHECK(lines_of(dir / "tracking/frames/times.txt") == 20);
  cv::VideoCapture capture(video);
  REQUIRE(capture.isOpened());
  CHECK(capture.get(cv::CAP_PROP_FRAME_COUNT) == 20);
}
