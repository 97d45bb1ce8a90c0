// vision.stereo_sequence through the real loader and executor: order, stamps (rate or times.txt),
// loop, the done signal, the active-sensing window, and every kind of bad input.
#include <catch2/catch.hpp>
#include <filesystem>
#include <fstream>
#include <opencv2/imgcodecs.hpp>

#include "sensor_task.hpp"

namespace {
using namespace agarre;
using agarre::vision::test::SensorTask;

// Frame k of a sequence is a uniform image of grey level first_level + 10 k: its identity.
void write_frames(const std::string& dir, int count, int first_level, cv::Size size = {32, 24},
                  const std::string& prefix = "frame_") {
  std::filesystem::create_directories(dir);
  for (int k = 0; k < count; ++k) {
    char name[64];
    std::snprintf(name, sizeof name, "%s%03d.png", prefix.c_str(), k);
    REQUIRE(cv::imwrite(dir + "/" + name, cv::Mat(size, CV_8UC1, cv::Scalar(first_level + 10 * k))));
  }
}

int level_of(const Image& image) { return image.pixels.at<uchar>(0, 0); }

std::string sequence(const std::string& left, const std::string& right, const std::string& more = "") {
  return R"(<component id="seq" type="vision.stereo_sequence"><param name="left" value=")" + left +
         R"("/><param name="right" value=")" + right + R"("/>)" + more + "</component>";
}
std::string param(const std::string& name, const std::string& value) {
  return R"(<param name=")" + name + R"(" value=")" + value + R"("/>)";
}

}  // namespace

TEST_CASE("a folder pair plays in name order, stamped at the rate, and says done at its last pair", "[sensors]") {
  const auto dir = agarre::test::scratch_dir("seq_folder");
  write_frames(dir + "/left", 3, 10);
  write_frames(dir + "/right", 3, 15);
  SensorTask task(sequence(dir + "/left", dir + "/right", param("rate_hz", "20")));
  for (int k = 0; k < 3; ++k) {
    task.step();
    const Image* left = task.value<Image>("seq.left");
    const Image* right = task.value<Image>("seq.right");
    REQUIRE(left != nullptr);
    REQUIRE(right != nullptr);
    CHECK(level_of(*left) == 10 + 10 * k);
    CHECK(level_of(*right) == 15 + 10 * k);
    CHECK(left->pixels.type() == CV_8UC1);
    CHECK(left->camera == "left");
    CHECK(right->camera == "right");
    CHECK(left->roi.empty());
    CHECK(task.stamp("seq.left").time_s == Approx(k / 20.0));
    CHECK(task.stamp("seq.right").time_s == Approx(k / 20.0));
    CHECK(task.raised(signal::done) == (k == 2));
  }
  CHECK_THAT(task.signal_detail(signal::done), Catch::Contains(dir + "/left") && Catch::Contains("3 frame(s)"));
  task.step();  // after the end: nothing
  CHECK(task.value<Image>("seq.left") == nullptr);
  CHECK(task.value<Image>("seq.right") == nullptr);
}

TEST_CASE("times.txt in a folder gives the order and the stamps", "[sensors]") {
  const auto dir = agarre::test::scratch_dir("seq_times");
  write_frames(dir + "/left", 3, 10);
  write_frames(dir + "/right", 3, 15);
  // Played in the list's order, not the names': 2, 0, 1.
  for (const char* side : {"left", "right"})
    std::ofstream(dir + "/" + side + "/times.txt") << "# written by vision.frame_writer\n"
                                                   << "frame_002.png 1.25\n\nframe_000.png 1.5  # late\nframe_001.png 2.0\n";
  SensorTask task(sequence(dir + "/left", dir + "/right"));
  const int expected_level[] = {30, 10, 20};
  const double expected_time[] = {1.25, 1.5, 2.0};
  for (int k = 0; k < 3; ++k) {
    task.step();
    const Image* left = task.value<Image>("seq.left");
    REQUIRE(left != nullptr);
    CHECK(level_of(*left) == expected_level[k]);
    CHECK(level_of(*task.value<Image>("seq.right")) == expected_level[k] + 5);
    CHECK(task.stamp("seq.left").time_s == expected_time[k]);
    CHECK(task.stamp("seq.right").time_s == expected_time[k]);
  }
  CHECK(task.raised(signal::done));
}

TEST_CASE("a list file names images relative to its folder", "[sensors]") {
  const auto dir = agarre::test::scratch_dir("seq_list");
  write_frames(dir + "/images", 2, 40, {32, 24}, "l");
  write_frames(dir + "/images", 2, 45, {32, 24}, "r");
  std::ofstream(dir + "/left.txt") << "images/l000.png\nimages/l001.png\n";
  std::ofstream(dir + "/right.txt") << "images/r000.png\nimages/r001.png\n";
  SensorTask task(sequence(dir + "/left.txt", dir + "/right.txt", param("rate_hz", "5")));
  task.step();
  task.step();
  CHECK(level_of(*task.value<Image>("seq.left")) == 50);
  CHECK(level_of(*task.value<Image>("seq.right")) == 55);
  CHECK(task.stamp("seq.left").time_s == Approx(0.2));
}

TEST_CASE("a looped sequence starts again with stamps that keep increasing, and never says done", "[sensors]") {
  const auto dir = agarre::test::scratch_dir("seq_loop");
  write_frames(dir + "/left", 2, 10);
  SensorTask task(sequence(dir + "/left", "", param("loop", "true") + param("rate_hz", "10")));
  const int expected_level[] = {10, 20, 10, 20, 10};
  for (int k = 0; k < 5; ++k) {
    task.step();
    const Image* left = task.value<Image>("seq.left");
    REQUIRE(left != nullptr);
    CHECK(level_of(*left) == expected_level[k]);
    CHECK(task.stamp("seq.left").time_s == Approx(k * 0.1));
    CHECK_FALSE(task.raised(signal::done));
  }
}

TEST_CASE("a mono sequence writes only left, and done_at_end=false keeps it silent", "[sensors]") {
  const auto dir = agarre::test::scratch_dir("seq_mono");
  write_frames(dir, 1, 10);
  SensorTask task(sequence(dir, "", param("done_at_end", "false") + param("grey", "false") + param("camera_left", "cam")));
  task.step();
  const Image* left = task.value<Image>("seq.left");
  REQUIRE(left != nullptr);
  CHECK(left->pixels.type() == CV_8UC3);
  CHECK(left->camera == "cam");
  CHECK(task.value<Image>("seq.right") == nullptr);
  CHECK_FALSE(task.raised(signal::done));
}

TEST_CASE("the requested window is stamped on the image, clipped to it", "[sensors][active]") {
  const auto dir = agarre::test::scratch_dir("seq_roi");
  write_frames(dir + "/left", 4, 10, {32, 24});
  write_frames(dir + "/right", 4, 15, {32, 24});
  SensorTask task(sequence(dir + "/left", dir + "/right"));
  task.feed_roi("seq.roi_left");
  task.set_roi(cv::Rect(20, 10, 30, 30));  // runs off the right and bottom edges
  task.step();
  CHECK(task.value<Image>("seq.left")->roi == cv::Rect(20, 10, 12, 14));
  CHECK(task.value<Image>("seq.left")->region() == cv::Rect(20, 10, 12, 14));
  CHECK(task.value<Image>("seq.right")->roi.empty());  // roi_right is not connected
  task.set_roi(cv::Rect(-5, -5, 10, 8));
  task.step();
  CHECK(task.value<Image>("seq.left")->roi == cv::Rect(0, 0, 5, 3));
  task.set_roi(cv::Rect(100, 100, 10, 10));  // entirely off the image: the whole image
  task.step();
  CHECK(task.value<Image>("seq.left")->roi.empty());
  task.clear_roi();  // absent this cycle: the whole image
  task.step();
  CHECK(task.value<Image>("seq.left")->roi.empty());
}

TEST_CASE("a frame that does not decode mid-run is skipped with its output absent", "[sensors]") {
  const auto dir = agarre::test::scratch_dir("seq_broken");
  write_frames(dir + "/left", 3, 10);
  write_frames(dir + "/right", 3, 15);
  std::ofstream(dir + "/left/frame_001.png", std::ios::trunc) << "not a png";
  SensorTask task(sequence(dir + "/left", dir + "/right"));
  task.step();
  CHECK(task.value<Image>("seq.left") != nullptr);
  task.step();
  CHECK(task.value<Image>("seq.left") == nullptr);
  CHECK(task.value<Image>("seq.right") != nullptr);
  CHECK(task.executor().failures().empty());
  task.step();
  REQUIRE(task.value<Image>("seq.left") != nullptr);
  CHECK(level_of(*task.value<Image>("seq.left")) == 30);
}

TEST_CASE("a frame of another size mid-run is skipped", "[sensors]") {
  const auto dir = agarre::test::scratch_dir("seq_resized");
  write_frames(dir, 2, 10);
  REQUIRE(cv::imwrite(dir + "/frame_001.png", cv::Mat(10, 10, CV_8UC1, cv::Scalar(1))));
  SensorTask task(sequence(dir, ""));
  task.step();
  CHECK(task.value<Image>("seq.left") != nullptr);
  task.step();
  CHECK(task.value<Image>("seq.left") == nullptr);
  CHECK(task.raised(signal::done));
}

TEST_CASE("bad sequences are refused with the parameter and the file named", "[sensors][errors]") {
  const auto dir = agarre::test::scratch_dir("seq_bad");
  write_frames(dir + "/three", 3, 10);
  write_frames(dir + "/two", 2, 10);
  write_frames(dir + "/big", 3, 10, {64, 48});
  std::filesystem::create_directories(dir + "/empty");
  std::ofstream(dir + "/empty/notes.md") << "no images here";

  CHECK_THAT(SensorTask::refusal(sequence("", "")), Catch::Contains("parameter 'left' is empty"));
  CHECK_THAT(SensorTask::refusal(sequence(dir + "/none", "")),
             Catch::Contains("parameter 'left': '" + dir + "/none' does not exist"));
  CHECK_THAT(SensorTask::refusal(sequence(dir + "/three", dir + "/empty")),
             Catch::Contains("parameter 'right': folder '" + dir + "/empty' holds no image file"));
  CHECK_THAT(SensorTask::refusal(sequence(dir + "/three", dir + "/two")),
             Catch::Contains("'left' has 3 frame(s)") && Catch::Contains("'right' has 2"));
  CHECK_THAT(SensorTask::refusal(sequence(dir + "/three", dir + "/big")),
             Catch::Contains("left and right images differ in size") && Catch::Contains("is 32x24") &&
                 Catch::Contains("is 64x48"));
  CHECK_THAT(SensorTask::refusal(sequence(dir + "/three", dir + "/empty/notes.md")),
             Catch::Contains("parameter 'right': list file '" + dir + "/empty/notes.md' line 1: expected"));

  std::ofstream(dir + "/missing.txt") << "# two frames\nthree/frame_000.png 0.0\nthree/frame_009.png 0.1\n";
  CHECK_THAT(SensorTask::refusal(sequence(dir + "/missing.txt", "")),
             Catch::Contains("list file '" + dir + "/missing.txt' line 3: names 'three/frame_009.png'") &&
                 Catch::Contains("does not exist"));
  std::ofstream(dir + "/badtime.txt") << "three/frame_000.png soon\n";
  CHECK_THAT(SensorTask::refusal(sequence(dir + "/badtime.txt", "")),
             Catch::Contains("line 1: time 'soon' is not a number"));
  std::ofstream(dir + "/backwards.txt") << "three/frame_000.png 1.0\nthree/frame_001.png 0.5\n";
  CHECK_THAT(SensorTask::refusal(sequence(dir + "/backwards.txt", "")),
             Catch::Contains("line 2: time 0.5 s is not after the previous line's"));
  std::ofstream(dir + "/mixed.txt") << "three/frame_000.png 1.0\nthree/frame_001.png\n";
  CHECK_THAT(SensorTask::refusal(sequence(dir + "/mixed.txt", "")), Catch::Contains("line 2: give a time on every line"));
  std::ofstream(dir + "/nothing.txt") << "# nothing\n\n";
  CHECK_THAT(SensorTask::refusal(sequence(dir + "/nothing.txt", "")), Catch::Contains("names no image"));

  std::filesystem::create_directories(dir + "/broken");
  std::ofstream(dir + "/broken/a.png") << "not a png";
  CHECK_THAT(SensorTask::refusal(sequence(dir + "/broken", "")),
             Catch::Contains("parameter 'left': '" + dir + "/broken/a.png' is not an image OpenCV can decode"));

  // A decompression bomb: a valid PNG header declaring 30000 x 30000 pixels is refused from its
  // header, before anything is decoded or allocated.
  std::filesystem::create_directories(dir + "/bomb");
  const unsigned char header[] = {0x89, 'P', 'N', 'G', '\r', '\n', 0x1a, '\n', 0, 0, 0, 13, 'I', 'H', 'D', 'R',
                                  0, 0, 0x75, 0x30, 0, 0, 0x75, 0x30, 8, 0, 0, 0, 0};
  std::ofstream(dir + "/bomb/a.png", std::ios::binary).write(reinterpret_cast<const char*>(header), sizeof header);
  CHECK_THAT(SensorTask::refusal(sequence(dir + "/bomb", "")),
             Catch::Contains("/bomb/a.png': its PNG header declares 30000 x 30000 pixels, more than the limit of 64000000 (refused before decoding)"));
}
