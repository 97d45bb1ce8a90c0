// The sensor model: gain, blur and noise, deterministic from (seed, frame, camera); the noise
// bank's windows.
#include <catch2/catch.hpp>
#include <opencv2/core.hpp>

#include "agarre/sim/sensor_model.hpp"

namespace agarre::sim {
namespace {

cv::Mat flat(int grey) { return cv::Mat(120, 160, CV_8UC1, cv::Scalar(grey)); }

bool same(const cv::Mat& a, const cv::Mat& b) { return cv::countNonZero(a != b) == 0; }

}  // namespace

TEST_CASE("noise is deterministic per (seed, frame, camera) and has the given sigma") {
  SensorEffects effects;
  effects.noise_sigma_grey = 4.0;
  effects.seed = 42;
  cv::Mat a = flat(128), b = flat(128), other_frame = flat(128), other_camera = flat(128), other_seed = flat(128);
  REQUIRE(apply_sensor_effects(effects, 10, 0, a).empty());
  REQUIRE(apply_sensor_effects(effects, 10, 0, b).empty());
  REQUIRE(apply_sensor_effects(effects, 11, 0, other_frame).empty());
  REQUIRE(apply_sensor_effects(effects, 10, 1, other_camera).empty());
  effects.seed = 43;
  REQUIRE(apply_sensor_effects(effects, 10, 0, other_seed).empty());
  CHECK(same(a, b));
  CHECK_FALSE(same(a, other_frame));
  CHECK_FALSE(same(a, other_camera));
  CHECK_FALSE(same(a, other_seed));
  cv::Scalar mean, stddev;
  cv::meanStdDev(a, mean, stddev);
  CHECK(mean[0] == Approx(128).margin(0.2));
  CHECK(stddev[0] == Approx(4.0).epsilon(0.05));
}

TEST_CASE("pre-drawn noise: a workspace gives the bytes of a fresh one, frames are uncorrelated, sigma holds") {
  SensorEffects effects;
  effects.noise_sigma_grey = 2.5;
  effects.seed = 7;
  SensorWorkspace kept;
  cv::Mat previous[2];
  double worst_correlation = 0.0;
  for (std::uint64_t frame = 0; frame < 12; ++frame) {
    for (int camera : {0, 1}) {
      cv::Mat image(480, 640, CV_8UC1, cv::Scalar(100)), fresh = image.clone();
      REQUIRE(apply_sensor_effects(effects, frame, camera, image, &kept).empty());
      if (frame < 2) {  // a fresh workspace draws the whole bank again: slow
        REQUIRE(apply_sensor_effects(effects, frame, camera, fresh).empty());
        CHECK(same(image, fresh));
      }
      cv::Mat noise;
      image.convertTo(noise, CV_32F, 1.0, -100.0);
      cv::Scalar mean, stddev;
      cv::meanStdDev(noise, mean, stddev);
      CHECK(std::abs(mean[0]) < 0.05);
      CHECK(stddev[0] == Approx(std::sqrt(2.5 * 2.5 + 1.0 / 12.0)).epsilon(0.02));  // + the rounding's
      if (!previous[camera].empty()) {
        // Against the camera's previous frame: a window of another bank image or at another
        // offset, so no pixel-wise correlation (a repeated window would give 1).
        const double correlation = noise.dot(previous[camera]) / (stddev[0] * stddev[0] * noise.total());
        worst_correlation = std::max(worst_correlation, std::abs(correlation));
      }
      if (camera == 1) {  // and the two cameras of one frame: always different bank images
        const double correlation = noise.dot(previous[0]) / (stddev[0] * stddev[0] * noise.total());
        worst_correlation = std::max(worst_correlation, std::abs(correlation));
      }
      previous[camera] = noise;
    }
  }
  CHECK(worst_correlation < 0.02);
  // A new sigma or image size draws a new bank.
  effects.noise_sigma_grey = 5.0;
  cv::Mat small = flat(100);
  REQUIRE(apply_sensor_effects(effects, 0, 0, small, &kept).empty());
  cv::Scalar mean, stddev;
  cv::meanStdDev(small, mean, stddev);
  CHECK(stddev[0] == Approx(5.0).epsilon(0.05));
}

TEST_CASE("noise after gain or blur takes the same bank in float") {
  SensorEffects effects;
  effects.noise_sigma_grey = 3.0;
  effects.seed = 5;
  cv::Mat integer_path = flat(100), float_path = flat(100);
  REQUIRE(apply_sensor_effects(effects, 3, 1, integer_path).empty());
  effects.gain = 1.0 + 1e-9;  // takes the float path; the same grey levels
  REQUIRE(apply_sensor_effects(effects, 3, 1, float_path).empty());
  cv::Mat difference;
  cv::absdiff(integer_path, float_path, difference);
  double worst = 0.0;
  cv::minMaxLoc(difference, nullptr, &worst);
  CHECK(worst <= 1.0);                                      // only ties of the rounding differ
  CHECK(cv::countNonZero(difference) < 0.001 * difference.total());
}

TEST_CASE("gain scales and saturates, blur spreads an edge, identity changes nothing") {
  SensorEffects effects;
  cv::Mat image = flat(100);
  image(cv::Rect(0, 0, 80, 120)).setTo(200);
  const cv::Mat original = image.clone();
  REQUIRE(apply_sensor_effects(effects, 0, 0, image).empty());
  CHECK(same(image, original));

  effects.gain = 1.5;
  REQUIRE(apply_sensor_effects(effects, 0, 0, image).empty());
  CHECK(image.at<std::uint8_t>(60, 100) == 150);
  CHECK(image.at<std::uint8_t>(60, 10) == 255);  // 300 saturates

  image = original.clone();
  effects.gain = 1.0;
  effects.blur_sigma_px = 2.0;
  SensorWorkspace work;
  REQUIRE(apply_sensor_effects(effects, 0, 0, image, &work).empty());
  CHECK(image.at<std::uint8_t>(60, 79) == Approx(150).margin(12));  // mid-edge
  CHECK(image.at<std::uint8_t>(60, 40) == 200);                      // far from it
  CHECK(image.at<std::uint8_t>(60, 120) == 100);
}

TEST_CASE("invalid effects or images are refused and leave the image alone") {
  SensorEffects effects;
  effects.noise_sigma_grey = -1.0;
  cv::Mat image = flat(50);
  const std::string error = apply_sensor_effects(effects, 0, 0, image);
  CHECK(error.find("noise_sigma_grey must be finite and >= 0, got -1") != std::string::npos);
  CHECK(same(image, flat(50)));
  effects = {};
  effects.blur_sigma_px = std::numeric_limits<double>::quiet_NaN();
  CHECK_FALSE(apply_sensor_effects(effects, 0, 0, image).empty());
  effects = {};
  effects.gain = 2.0;
  cv::Mat colour(10, 10, CV_8UC3, cv::Scalar::all(1));
  CHECK(apply_sensor_effects(effects, 0, 0, colour).find("CV_8UC1") != std::string::npos);
}

}  // namespace agarre::sim
