#include "image_checks.hpp"

#include <sstream>

#include <opencv2/core.hpp>
#include <opencv2/core/check.hpp>

namespace agarre::vision::detail {

InputCheck check_image(const cv::Mat& image, const cv::Rect& roi, std::int64_t max_pixels) {
  InputCheck check;
  if (image.empty()) {
    check.problem = InputProblem::empty;
    check.message = "the image is empty";
    return check;
  }
  if (image.dims != 2) {
    check.problem = InputProblem::wrong_type;
    check.message = "the image has " + std::to_string(image.dims) + " dimensions, 2 are needed";
    return check;
  }
  const auto pixels = static_cast<std::int64_t>(image.cols) * image.rows;
  if (pixels > max_pixels) {
    std::ostringstream out;
    out << "the image has " << image.cols << "x" << image.rows << " pixels, more than max_pixels = "
        << max_pixels;
    check.problem = InputProblem::too_large;
    check.message = out.str();
    return check;
  }
  check.region = roi & cv::Rect(0, 0, image.cols, image.rows);
  if (check.region.empty()) {
    std::ostringstream out;
    out << "the region of interest " << describe_region(roi) << " does not overlap the " << image.cols << "x"
        << image.rows << " image";
    check.problem = InputProblem::roi_outside_image;
    check.message = out.str();
  }
  return check;
}

std::string type_name(int type) { return cv::typeToString(type); }

std::string describe_region(const cv::Rect& region) {
  std::ostringstream out;
  out << "(x " << region.x << ", y " << region.y << ", " << region.width << "x" << region.height << ")";
  return out.str();
}

std::optional<int> single_grey_level(const cv::Mat& grey) {
  double low = 0.0;
  double high = 0.0;
  cv::minMaxLoc(grey, &low, &high);
  if (low != high) return std::nullopt;
  return static_cast<int>(low);
}

std::string single_grey_level_message(int level) {
  return "not bimodal: every pixel has grey level " + std::to_string(level);
}

}  // namespace agarre::vision::detail
