// Checks of the images given to binarizers and extractors, with the messages users see.
#pragma once

#include <cstdint>
#include <optional>
#include <string>

#include <opencv2/core/mat.hpp>

namespace agarre::vision::detail {

enum class InputProblem { empty, wrong_type, too_large, roi_outside_image };

struct InputCheck {
  std::optional<InputProblem> problem;
  std::string message;
  cv::Rect region;  // the part to process, clipped to the image, when there is no problem
};

// Checks emptiness and size, then clips `roi` to the image. Type checks are the caller's,
// since binarizers and extractors accept different types.
InputCheck check_image(const cv::Mat& image, const cv::Rect& roi, std::int64_t max_pixels);

std::string type_name(int type);
// "(x 10, y 20, 64x48)"
std::string describe_region(const cv::Rect& region);

// The grey level of an 8-bit image whose pixels all have the same one; nullopt otherwise.
std::optional<int> single_grey_level(const cv::Mat& grey);
std::string single_grey_level_message(int level);

}  // namespace agarre::vision::detail
