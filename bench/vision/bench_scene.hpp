// The scene of the perception benchmarks: one 640x480 image holding one object with a hole.
#pragma once

#include <opencv2/core.hpp>
#include <opencv2/imgproc.hpp>

namespace agarre::bench {

// A dark rounded plate with a round hole on a light background, with camera-like noise.
inline const cv::Mat& scene() {
  static const cv::Mat image = [] {
    cv::Mat grey(480, 640, CV_8UC1, cv::Scalar(200));
    cv::ellipse(grey, cv::RotatedRect({330.0f, 250.0f}, {260.0f, 170.0f}, 25.0f), cv::Scalar(60), cv::FILLED);
    cv::circle(grey, {350, 240}, 35, cv::Scalar(200), cv::FILLED);
    cv::Mat noise(grey.size(), CV_16SC1);
    cv::RNG rng(42);
    rng.fill(noise, cv::RNG::NORMAL, 0, 4);
    cv::Mat noisy;
    cv::add(grey, noise, noisy, cv::noArray(), CV_8U);
    return noisy;
  }();
  return image;
}

}  // namespace agarre::bench
