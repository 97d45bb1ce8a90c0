// Otsu's global threshold (cv::threshold with THRESH_OTSU), an alternative to the thesis's
// histogram-valley binarization (§4.2.1) behind the same interface.
#pragma once

#include "agarre/vision/binarizer.hpp"

namespace agarre::vision {

// Otsu always finds a threshold, bimodal image or not; it only refuses single-grey-level
// images, where there is nothing to separate.
class OtsuBinarizer final : public Binarizer {
 public:
  explicit OtsuBinarizer(Polarity polarity = Polarity::automatic, std::int64_t max_pixels = default_max_pixels);
  std::string_view method() const override { return "otsu"; }

 private:
  BinarizationResult binarize_grey(const cv::Mat& grey, cv::Mat& binary) override;
};

}  // namespace agarre::vision
