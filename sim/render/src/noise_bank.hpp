// The pre-drawn camera noise of the sensor model (sensor_model.hpp): kImages Gaussian images of
// sigma grey levels, each kMargin pixels wider and taller than the camera image, drawn once per
// (seed, sigma, image size). A frame's noise is a window of one of them, chosen with its offset
// from (seed, frame, camera): adding it costs two saturating 8-bit passes instead of one
// Gaussian draw per pixel (1.4-1.7 ms per 640x480 image).
#pragma once

#include <cstdint>
#include <opencv2/core/mat.hpp>

namespace agarre::sim::detail {

class NoiseBank final {
 public:
  static constexpr int kImages = 8;   // even: the left camera (0) takes the even ones, the right the odd
  static constexpr int kMargin = 64;  // window offsets 0..kMargin-1 in x and y

  NoiseBank(std::uint64_t seed, double sigma_grey, cv::Size image_size);
  bool made_for(std::uint64_t seed, double sigma_grey, cv::Size image_size) const;

  // Which image and window of the bank a frame of a camera uses.
  struct Window {
    int image = 0;
    cv::Point offset;
  };
  static Window window(std::uint64_t seed, std::uint64_t frame_index, int camera_index);

  // The frame's noise as views (no copy) into the bank: in float, and rounded to whole grey
  // levels split by sign (positive part, negative part), so that an 8-bit image without gain
  // or blur takes it with two saturating 8-bit passes.
  cv::Mat noise(const Window& w) const;
  cv::Mat rounded_positive(const Window& w) const;
  cv::Mat rounded_negative(const Window& w) const;

 private:
  cv::Rect rect(const Window& w) const { return {w.offset, size_}; }

  std::uint64_t seed_;
  double sigma_;
  cv::Size size_;
  cv::Mat noise_[kImages];     // CV_32FC1
  cv::Mat positive_[kImages];  // CV_8UC1, max(0, round(noise)) saturated
  cv::Mat negative_[kImages];  // CV_8UC1, max(0, -round(noise)) saturated
};

}  // namespace agarre::sim::detail
