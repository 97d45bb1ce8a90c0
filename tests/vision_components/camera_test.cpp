// vision.camera without a camera: a missing device is refused with its name, and a video file
// written here with cv::VideoWriter (MJPG) plays back frame by frame through `url`.
#include <catch2/catch.hpp>
#include <opencv2/videoio.hpp>

#include "sensor_task.hpp"

namespace {
using namespace agarre;
using agarre::vision::test::SensorTask;

constexpr int kFrames = 5;
constexpr double kVideoFps = 10.0;

// Frame k is uniform at grey level 40 k + 20: MJPG keeps a flat image's level within a few units.
std::string write_video(const std::string& dir) {
  const std::string file = dir + "/clip.avi";
  cv::VideoWriter writer(file, cv::VideoWriter::fourcc('M', 'J', 'P', 'G'), kVideoFps, cv::Size(64, 48), true);
  REQUIRE(writer.isOpened());
  for (int k = 0; k < kFrames; ++k) writer.write(cv::Mat(48, 64, CV_8UC3, cv::Scalar::all(40 * k + 20)));
  writer.release();
  return file;
}

int level_of(const Image& image) { return image.pixels.at<uchar>(24, 32); }

std::string camera(const std::string& params) {
  return R"(<component id="cam" type="vision.camera">)" + params + "</component>";
}
std::string url(const std::string& file) { return R"(<param name="url" value=")" + file + R"("/>)"; }

}  // namespace

TEST_CASE("a camera device that does not exist is refused with its name", "[sensors][errors]") {
  CHECK_THAT(SensorTask::refusal(camera(R"(<param name="device" value="57"/>)")),
             Catch::Contains("component 'cam' (vision.camera) refused its configuration: cannot open camera device 57 "
                             "(/dev/video57 does not exist)"));
}

TEST_CASE("a video file that does not exist is refused with its name", "[sensors][errors]") {
  const auto dir = agarre::test::scratch_dir("camera_missing");
  CHECK_THAT(SensorTask::refusal(camera(url(dir + "/none.avi"))),
             Catch::Contains("cannot open '" + dir + "/none.avi' (no such file)"));
}

TEST_CASE("a file that is no video is refused with its name", "[sensors][errors]") {
  const auto dir = agarre::test::scratch_dir("camera_not_video");
  agarre::test::write_file(dir + "/notes.avi", "not a video");
  CHECK_THAT(SensorTask::refusal(camera(url(dir + "/notes.avi"))),
             Catch::Contains("cannot open '" + dir + "/notes.avi' (not a video file OpenCV can decode)"));
}

TEST_CASE("a video file plays frame by frame, stamped with its times, then says done", "[sensors]") {
  const auto file = write_video(agarre::test::scratch_dir("camera_file"));
  SensorTask task(camera(url(file) + R"(<param name="camera" value="right"/>)"));
  task.feed_roi("cam.roi");
  task.set_roi(cv::Rect(60, 40, 10, 10));
  for (int k = 0; k < kFrames; ++k) {
    task.step();
    const Image* image = task.value<Image>("cam.image");
    REQUIRE(image != nullptr);
    CHECK(image->pixels.type() == CV_8UC1);
    CHECK(image->pixels.size() == cv::Size(64, 48));
    CHECK(std::abs(level_of(*image) - (40 * k + 20)) <= 3);
    CHECK(image->camera == "right");
    CHECK(image->roi == cv::Rect(60, 40, 4, 8));
    CHECK(task.stamp("cam.image").time_s == Approx(k / kVideoFps));
    CHECK_FALSE(task.raised(signal::done));
  }
  task.step();
  CHECK(task.value<Image>("cam.image") == nullptr);
  REQUIRE(task.raised(signal::done));
  CHECK_THAT(task.signal_detail(signal::done), Catch::Contains("after 5 frame(s)"));
}

TEST_CASE("a looped video file starts again at its first frame", "[sensors]") {
  const auto file = write_video(agarre::test::scratch_dir("camera_loop"));
  SensorTask task(camera(url(file) + R"(<param name="loop" value="true"/><param name="grey" value="false"/>)"));
  for (int k = 0; k < 2 * kFrames + 1; ++k) {
    task.step();
    const Image* image = task.value<Image>("cam.image");
    REQUIRE(image != nullptr);
    CHECK(image->pixels.type() == CV_8UC3);
    CHECK(std::abs(level_of(*image) - (40 * (k % kFrames) + 20)) <= 3);
    CHECK(task.stamp("cam.image").time_s == Approx(k / kVideoFps));
    CHECK_FALSE(task.raised(signal::done));
  }
}
