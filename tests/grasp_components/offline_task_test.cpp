// The offline task of the grasp package runs end to end from the source tree:
// tasks/grasp_still_images.xml plays MPEG-7 silhouettes through perception and the grasp
// search and writes one annotated PNG per image.
#include <catch2/catch.hpp>

#include <filesystem>
#include <fstream>

#include <opencv2/imgcodecs.hpp>

#include "test_support.hpp"

namespace {
namespace fs = std::filesystem;
using namespace agarre;

std::size_t list_entries(const fs::path& file) {
  std::ifstream in(file);
  std::size_t n = 0;
  for (std::string line; std::getline(in, line);) n += !line.empty() && line[0] != '#';
  return n;
}

}  // namespace

TEST_CASE("the still-image task writes one annotated PNG per listed image", "[example]") {
  const fs::path list = fs::path(agarre::test::source_dir()) / "tasks/data/grasp_examples.txt";
  const std::size_t images = list_entries(list);
  REQUIRE(images >= 5);
  const fs::path out = agarre::test::scratch_dir("grasp_still_images");
  auto loaded = agarre::test::load_file(agarre::test::source_dir() + "/tasks/grasp_still_images.xml",
                                        {{"camera.left", list.string()}, {"writer.folder", out.string()}});
  INFO(loaded.errors());
  REQUIRE(loaded.task);
  Executor ex(*loaded.task);
  const RunResult result = ex.run();
  REQUIRE(result.ok());
  CHECK(result.cycles == images);
  CHECK(result.stop_reason == "done signal from camera");
  CHECK(list_entries(out / "times.txt") == images);
  std::size_t pngs = 0;
  for (const auto& entry : fs::directory_iterator(out)) {
    if (entry.path().extension() != ".png") continue;
    ++pngs;
    const cv::Mat frame = cv::imread(entry.path().string(), cv::IMREAD_UNCHANGED);
    CHECK(frame.type() == CV_8UC3);
    CHECK(frame.size() == cv::Size(256, 256));
  }
  CHECK(pngs == images);
  // Each silhouette has a grasp: the search never lost one, so no `infeasible`.
  for (const Signal& s : result.signals) CHECK(s.name != "infeasible");
}
