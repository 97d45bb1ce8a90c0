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

TEST_CASE("the example tasks make a stereo sequence and write its annotated perception video", "[example]") {
  const fs::path dir = agarre::test::scratch_dir("example_tasks");
  const std::string left = (dir / "sequence/left").string(), right = (dir / "sequence/right").string();
  const RunResult made =
      run_task("make_stereo_sequence.xml", {{"left_files.folder", left}, {"right_files.folder", right}}, 20);
  REQUIRE(made.ok());
  CHECK(lines_of(fs::path(left) / "times.txt") == 20);
  CHECK(lines_of(fs::path(right) / "times.txt") == 20);

  const std::string video = (dir / "perception/stereo.avi").string();
  const RunResult seen = run_task("perception_stereo_sequence.xml", {{"camera.left", left},
                                                                     {"camera.right", right},
                                                                     {"recorder.folder", (dir / "perception/frames").string()},
                                                                     {"recorder.video", video},
                                                                     {"recorder.window", "off"}});
  REQUIRE(seen.ok());
  CHECK(seen.cycles == 20);
  CHECK(seen.stop_reason == "done signal from camera");
  // The object stays in view: no `lost` from either camera.
  for (const Signal& s : seen.signals) CHECK(s.name != "lost");
  CHECK(lines_of(dir / "perception/frames/times.txt") == 20);
  cv::VideoCapture capture(video);
  REQUIRE(capture.isOpened());
  CHECK(capture.get(cv::CAP_PROP_FRAME_COUNT) == 20);
  cv::Mat frame;
  REQUIRE(capture.read(frame));
  CHECK(frame.cols == 640 + 640 + 8);  // both views and the gap between them
  CHECK(frame.rows == 480);
}
