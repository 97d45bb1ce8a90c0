#include "agarre/vision/adaptive_binarizer.hpp"

#include <limits>
#include <sstream>
#include <stdexcept>

#include <opencv2/core.hpp>
#include <opencv2/imgproc.hpp>

#include "image_checks.hpp"

namespace agarre::vision {

AdaptiveBinarizer::AdaptiveBinarizer(AdaptiveParams params, Polarity polarity, std::int64_t max_pixels)
    : Binarizer(polarity, max_pixels), params_(params) {
  if (params.block_size < 3 || params.block_size % 2 == 0) {
    throw std::invalid_argument("block_size must be odd and at least 3, got " + std::to_string(params.block_size));
  }
  if (!(params.offset >= 0.0 && params.offset <= 255.0)) {
    std::ostringstream message;
    message << "offset must be in [0, 255], got " << params.offset;
    throw std::invalid_argument(message.str());
  }
}

BinarizationResult AdaptiveBinarizer::binarize_grey(const cv::Mat& grey, cv::Mat& binary) {
  if (const auto level = detail::single_grey_level(grey)) {
    return failure(BinarizationStatus::single_grey_level, detail::single_grey_level_message(*level));
  }
  // cv::adaptiveThreshold marks src > mean - C (THRESH_BINARY) or its complement (_INV):
  // light objects are "lighter than mean + offset" (C = -offset), dark objects "not lighter
  // than mean - offset".
  const int method = params_.local_mean == LocalMean::box ? cv::ADAPTIVE_THRESH_MEAN_C : cv::ADAPTIVE_THRESH_GAUSSIAN_C;
  const auto apply = [&](Polarity p, cv::Mat& out) {
    const bool light = p == Polarity::light_objects;
    cv::adaptiveThreshold(grey, out, 255, method, light ? cv::THRESH_BINARY : cv::THRESH_BINARY_INV,
                          params_.block_size, light ? -params_.offset : params_.offset);
  };
  if (polarity() != Polarity::automatic) {
    apply(polarity(), binary);
    return success(std::numeric_limits<double>::quiet_NaN(), polarity());
  }
  // Automatic: objects are what stands out from its neighbourhood, and they are the minority,
  // so the side with more outstanding pixels is the objects' (a global split such as Otsu's
  // would follow the illumination gradient this binarizer exists for). Costs two passes.
  apply(Polarity::light_objects, binary);
  apply(Polarity::dark_objects, dark_buffer_);
  if (cv::countNonZero(dark_buffer_) >= cv::countNonZero(binary)) {
    dark_buffer_.copyTo(binary);
    return success(std::numeric_limits<double>::quiet_NaN(), Polarity::dark_objects);
  }
  return success(std::numeric_limits<double>::quiet_NaN(), Polarity::light_objects);
}

}  // namespace agarre::vision
