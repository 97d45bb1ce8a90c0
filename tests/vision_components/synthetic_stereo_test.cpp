// vision.synthetic_stereo: the views are the exact projections of the object (centroid and
// disparity against eqs. 4.14-4.15), rendering inside a window changes only that window, and the
// same seed gives the same images.
#include <catch2/catch.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "sensor_task.hpp"

namespace {
using namespace agarre;
using agarre::vision::test::SensorTask;

// The simulated head (sim_stereo_head.xml): fx = f / d_u = 0.004 / 6e-6 px, baseline 6 cm.
constexpr double kFocalPx = 0.004 / 6e-6;
constexpr double kBaselineM = 0.06;

std::string synthetic(const std::string& params) {
  return R"(<component id="sim" type="vision.synthetic_stereo">)" + params + "</component>";
}
std::string param(const std::string& name, const std::string& value) {
  return R"(<param name=")" + name + R"(" value=")" + value + R"("/>)";
}

// Centroid of the pixels brighter than halfway between background and object.
cv::Point2d thresholded_centroid(const cv::Mat& grey, double threshold) {
  cv::Mat mask;
  cv::threshold(grey, mask, threshold, 255, cv::THRESH_BINARY);
  const cv::Moments m = cv::moments(mask, true);
  REQUIRE(m.m00 > 0);
  return {m.m10 / m.m00, m.m01 / m.m00};
}

int changed_pixels(const cv::Mat& a, const cv::Mat& b) { return cv::countNonZero(a != b); }

}  // namespace

TEST_CASE("the ground-truth centroids match the rendered views and the disparity is f b / Z", "[sensors][synthetic]") {
  const std::string shape = GENERATE(std::string("rectangle_with_hole"), std::string("ring"), std::string("disk"),
                                     std::string(AGARRE_MPEG7_DIR) + "/Bone-1.png");
  const double depth_m = GENERATE(0.3, 0.5);
  INFO(shape << " at " << depth_m << " m");
  SensorTask task(synthetic(param("shape", shape) + param("depth_m", std::to_string(depth_m)) + param("x_m", "0.01") +
                            param("y_m", "-0.015") + param("theta_rad", "0.4") + param("vx_mps", "0.02") +
                            param("omega_radps", "0.5") + param("light_gradient", "30") + param("noise_sigma", "2")));
  for (int cycle = 0; cycle < 3; ++cycle) {
    task.step();
    const Image* left = task.value<Image>("sim.left");
    const Image* right = task.value<Image>("sim.right");
    const cv::Point2d* left_truth = task.value<cv::Point2d>("sim.left_centroid");
    const cv::Point2d* right_truth = task.value<cv::Point2d>("sim.right_centroid");
    REQUIRE((left && right && left_truth && right_truth));
    CHECK(left->pixels.size() == cv::Size(640, 480));
    CHECK(left->pixels.type() == CV_8UC1);
    CHECK(left->camera == "left");
    CHECK(right->camera == "right");
    const cv::Point2d seen_left = thresholded_centroid(left->pixels, 130);
    const cv::Point2d seen_right = thresholded_centroid(right->pixels, 130);
    CHECK(cv::norm(seen_left - *left_truth) < 0.5);
    CHECK(cv::norm(seen_right - *right_truth) < 0.5);
    CHECK(left_truth->x - right_truth->x == Approx(kFocalPx * kBaselineM / depth_m).margin(1e-9));
    CHECK(seen_left.x - seen_right.x == Approx(kFocalPx * kBaselineM / depth_m).margin(0.5));
    CHECK(left_truth->y == Approx(right_truth->y));
  }
}

TEST_CASE("without noise and uneven light the grey-level centroid is the ground truth", "[sensors][synthetic]") {
  const double theta = GENERATE(0.0, 0.3, 1.2, 2.5);
  SensorTask task(synthetic(param("theta_rad", std::to_string(theta)) + param("x_m", "-0.02") + param("y_m", "0.013")));
  task.step();
  for (const char* side : {"left", "right"}) {
    INFO(side << " view, theta " << theta);
    cv::Mat above_background;
    cv::subtract(task.value<Image>(std::string("sim.") + side)->pixels, cv::Scalar(60), above_background);
    const cv::Moments m = cv::moments(above_background, false);
    const cv::Point2d seen(m.m10 / m.m00, m.m01 / m.m00);
    CHECK(cv::norm(seen - *task.value<cv::Point2d>(std::string("sim.") + side + "_centroid")) < 0.05);
  }
}

TEST_CASE("the object is where eqs. 4.14-4.15 project it, and moves with its velocity", "[sensors][synthetic]") {
  SensorTask task(synthetic(param("x_m", "0.02") + param("y_m", "0.01") + param("vx_mps", "-0.05") +
                            param("vy_mps", "0.02") + param("depth_m", "0.5")),
                  0.2);
  for (int cycle = 0; cycle < 3; ++cycle) {
    task.step();
    const double t = 0.2 * cycle, x = 0.02 - 0.05 * t, y = 0.01 + 0.02 * t;
    const cv::Point2d* left = task.value<cv::Point2d>("sim.left_centroid");
    const cv::Point2d* right = task.value<cv::Point2d>("sim.right_centroid");
    CHECK(left->x == Approx(319.5 + kFocalPx * x / 0.5));
    CHECK(left->y == Approx(239.5 + kFocalPx * y / 0.5));
    CHECK(right->x == Approx(319.5 + kFocalPx * (x - kBaselineM) / 0.5));
  }
}

TEST_CASE("the built-in head is the head of sim_stereo_head.xml", "[sensors][synthetic]") {
  const std::string calibration = agarre::test::source_dir() + "/plugins/vision/camera/data/sim_stereo_head.xml";
  SensorTask built_in(synthetic(param("noise_sigma", "3")));
  SensorTask from_file(synthetic(param("noise_sigma", "3") + param("calibration", calibration)));
  built_in.step();
  from_file.step();
  CHECK(changed_pixels(built_in.value<Image>("sim.left")->pixels, from_file.value<Image>("sim.left")->pixels) == 0);
  CHECK(changed_pixels(built_in.value<Image>("sim.right")->pixels, from_file.value<Image>("sim.right")->pixels) == 0);
}

TEST_CASE("rendering inside a window changes only the window, which the image carries", "[sensors][synthetic][active]") {
  const std::string params = param("noise_sigma", "4") + param("light_gradient", "20") + param("vx_mps", "0.01");
  SensorTask whole(synthetic(params));
  SensorTask windowed(synthetic(params));
  windowed.feed_roi("sim.roi_left");
  const cv::Rect windows[] = {cv::Rect(250, 180, 140, 120), cv::Rect(600, 400, 100, 100), cv::Rect(10, 10, 50, 40)};
  const cv::Rect clipped[] = {cv::Rect(250, 180, 140, 120), cv::Rect(600, 400, 40, 80), cv::Rect(10, 10, 50, 40)};
  whole.step();
  windowed.set_roi(windows[0]);
  windowed.step();
  for (int k = 0; k < 3; ++k) {
    if (k > 0) {
      whole.step();
      windowed.set_roi(windows[k]);
      windowed.step();
    }
    const Image& full = *whole.value<Image>("sim.left");
    const Image& part = *windowed.value<Image>("sim.left");
    CHECK(full.roi.empty());
    CHECK(part.roi == clipped[k]);
    // Outside the window: the lit background without noise, whatever was rendered before.
    cv::Mat outside_mask(part.pixels.size(), CV_8UC1, cv::Scalar(255));
    outside_mask(clipped[k]) = cv::Scalar(0);
    cv::Mat lit_background(part.pixels.size(), CV_8UC1);
    for (int u = 0; u < lit_background.cols; ++u)
      lit_background.col(u) = cv::Scalar(cv::saturate_cast<uchar>(60.0 + 20.0 * (u / 639.0 - 0.5)));
    cv::Mat differs = part.pixels != lit_background;
    differs.setTo(0, ~outside_mask);
    CHECK(cv::countNonZero(differs) == 0);
    if (k == 0) {
      // The object (in the window) is rendered the same; noise comes from the window's own draws.
      const cv::Mat in_full = full.pixels(clipped[0]), in_part = part.pixels(clipped[0]);
      cv::Mat diff;
      cv::absdiff(in_full, in_part, diff);
      CHECK(cv::mean(diff)[0] < 6.0);
      CHECK(cv::norm(thresholded_centroid(in_part, 130) - thresholded_centroid(in_full, 130)) < 0.2);
    }
  }
  CHECK(windowed.value<Image>("sim.right")->roi.empty());  // roi_right is not connected: the whole view
}

TEST_CASE("the same seed gives the same images, another seed other noise", "[sensors][synthetic]") {
  const std::string params = param("noise_sigma", "5") + param("shape", "ring");
  SensorTask a(synthetic(params)), b(synthetic(params)), c(synthetic(params + param("seed", "2")));
  for (int cycle = 0; cycle < 2; ++cycle) {
    a.step();
    b.step();
    c.step();
    CHECK(changed_pixels(a.value<Image>("sim.left")->pixels, b.value<Image>("sim.left")->pixels) == 0);
    CHECK(changed_pixels(a.value<Image>("sim.right")->pixels, b.value<Image>("sim.right")->pixels) == 0);
    CHECK(changed_pixels(a.value<Image>("sim.left")->pixels, c.value<Image>("sim.left")->pixels) > 1000);
  }
}

TEST_CASE("bad synthetic scenes are refused with the parameter named", "[sensors][synthetic][errors]") {
  const auto dir = agarre::test::scratch_dir("synthetic_bad");
  CHECK_THAT(SensorTask::refusal(synthetic(param("shape", dir + "/none.png"))),
             Catch::Contains("parameter 'shape': silhouette file '" + dir + "/none.png' does not exist"));
  REQUIRE(cv::imwrite(dir + "/black.png", cv::Mat::zeros(20, 20, CV_8UC1)));
  CHECK_THAT(SensorTask::refusal(synthetic(param("shape", dir + "/black.png"))), Catch::Contains("has no object pixel"));
  CHECK_THAT(SensorTask::refusal(synthetic(param("calibration", dir + "/none.xml"))),
             Catch::Contains("parameter 'calibration': ") && Catch::Contains("none.xml"));
  CHECK_THAT(SensorTask::refusal(synthetic(param("object_grey", "60"))), Catch::Contains("the object would be invisible"));
}
