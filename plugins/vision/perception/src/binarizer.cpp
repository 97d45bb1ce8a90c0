// Input checks and colour conversion common to every binarizer.
#include "agarre/vision/binarizer.hpp"

#include <stdexcept>

#include <opencv2/imgproc.hpp>

#include "image_checks.hpp"

namespace agarre::vision {

Binarizer::Binarizer(Polarity polarity, std::int64_t max_pixels)
    : polarity_(polarity), max_pixels_(max_pixels) {
  if (max_pixels < 1) {
    throw std::invalid_argument("max_pixels must be at least 1, got " + std::to_string(max_pixels));
  }
}

BinarizationResult Binarizer::binarize(const cv::Mat& image, cv::Mat& binary) {
  return binarize(image, binary, cv::Rect(0, 0, image.cols, image.rows));
}

BinarizationResult Binarizer::binarize(const cv::Mat& image, cv::Mat& binary, const cv::Rect& roi) {
  const detail::InputCheck check = detail::check_image(image, roi, max_pixels_);
  if (check.problem) {
    switch (*check.problem) {
      case detail::InputProblem::empty: return failure(BinarizationStatus::empty_image, check.message);
      case detail::InputProblem::wrong_type: return failure(BinarizationStatus::wrong_type, check.message);
      case detail::InputProblem::too_large: return failure(BinarizationStatus::too_large, check.message);
      case detail::InputProblem::roi_outside_image:
        return failure(BinarizationStatus::roi_outside_image, check.message);
    }
  }
  const int type = image.type();
  if (type != CV_8UC1 && type != CV_8UC3 && type != CV_8UC4) {
    return failure(BinarizationStatus::wrong_type,
                   "image type " + detail::type_name(type) +
                       " is not supported: give 8-bit grey (CV_8UC1) or 8-bit BGR/BGRA colour "
                       "(CV_8UC3, CV_8UC4); scale deeper images to 8 bits with cv::Mat::convertTo "
                       "and the sensor's bit depth");
  }
  if (binary.size() != image.size() || binary.type() != CV_8UC1) {
    binary.create(image.size(), CV_8UC1);
    binary.setTo(0);
  }
  cv::Mat binary_region = binary(check.region);
  if (type == CV_8UC1) return binarize_grey(image(check.region), binary_region);
  cv::cvtColor(image(check.region), grey_buffer_, type == CV_8UC3 ? cv::COLOR_BGR2GRAY : cv::COLOR_BGRA2GRAY);
  return binarize_grey(grey_buffer_, binary_region);
}

BinarizationResult Binarizer::failure(BinarizationStatus status, std::string reason) {
  BinarizationResult result;
  result.ok = false;
  result.status = status;
  result.reason = std::move(reason);
  return result;
}

BinarizationResult Binarizer::success(double threshold, Polarity applied) {
  BinarizationResult result;
  result.ok = true;
  result.threshold = threshold;
  result.polarity = applied;
  return result;
}

Polarity Binarizer::resolve_polarity(std::int64_t bright_pixels, std::int64_t total_pixels) const {
  if (polarity_ != Polarity::automatic) return polarity_;
  return 2 * bright_pixels < total_pixels ? Polarity::light_objects : Polarity::dark_objects;
}

}  // namespace agarre::vision
