#include "agarre/vision/otsu_binarizer.hpp"

#include <opencv2/core.hpp>
#include <opencv2/imgproc.hpp>

#include "image_checks.hpp"

namespace agarre::vision {

OtsuBinarizer::OtsuBinarizer(Polarity polarity, std::int64_t max_pixels) : Binarizer(polarity, max_pixels) {}

BinarizationResult OtsuBinarizer::binarize_grey(const cv::Mat& grey, cv::Mat& binary) {
  if (const auto level = detail::single_grey_level(grey)) {
    return failure(BinarizationStatus::single_grey_level, detail::single_grey_level_message(*level));
  }
  if (polarity() != Polarity::automatic) {
    const bool light = polarity() == Polarity::light_objects;
    const double threshold =
        cv::threshold(grey, binary, 0, 255, (light ? cv::THRESH_BINARY : cv::THRESH_BINARY_INV) | cv::THRESH_OTSU);
    return success(threshold, polarity());
  }
  // Automatic: count the bright class, then invert when it is the background.
  const double threshold = cv::threshold(grey, binary, 0, 255, cv::THRESH_BINARY | cv::THRESH_OTSU);
  const auto bright = static_cast<std::int64_t>(cv::countNonZero(binary));
  const Polarity applied = resolve_polarity(bright, static_cast<std::int64_t>(grey.total()));
  if (applied == Polarity::dark_objects) cv::bitwise_not(binary, binary);
  return success(threshold, applied);
}

}  // namespace agarre::vision
