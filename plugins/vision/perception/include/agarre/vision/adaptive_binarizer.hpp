// Adaptive (local) thresholding (cv::adaptiveThreshold), an alternative to the thesis's
// histogram-valley binarization (§4.2.1) for unevenly lit scenes, behind the same interface.
#pragma once

#include "agarre/vision/binarizer.hpp"

namespace agarre::vision {

enum class LocalMean { box, gaussian };

struct AdaptiveParams {
  // Side of the square neighbourhood, in pixels (odd, >= 3). A pixel is compared with the
  // mean of its neighbourhood, so the interior of an object wider than about the block size
  // has no background to compare with and is lost: 101 px keeps objects up to about 100 px
  // across whole in a 640x480 view while following illumination gradients over a fifth of it.
  int block_size = 101;
  // How much darker (dark objects) or lighter (light objects) than the local mean a pixel
  // must be to be an object pixel, in grey levels: 10 is about three noise standard
  // deviations of an 8-bit camera, so flat background is not speckled.
  double offset = 10.0;
  // The box mean is a running sum (cost independent of the block); the Gaussian weighs the
  // centre more and costs a 101-tap filter.
  LocalMean local_mean = LocalMean::box;
};

// The threshold changes across the image: result.threshold is NaN. With automatic polarity the
// objects are on the side (darker or lighter than the local mean by more than the offset)
// with more pixels: objects stand out from their surroundings, the background does not.
class AdaptiveBinarizer final : public Binarizer {
 public:
  // Throws std::invalid_argument naming the parameter when a value is out of range.
  explicit AdaptiveBinarizer(AdaptiveParams params = {}, Polarity polarity = Polarity::automatic,
                             std::int64_t max_pixels = default_max_pixels);
  std::string_view method() const override { return "adaptive"; }
  const AdaptiveParams& params() const { return params_; }

 private:
  BinarizationResult binarize_grey(const cv::Mat& grey, cv::Mat& binary) override;

  AdaptiveParams params_;
  cv::Mat dark_buffer_;  // the dark-objects pass of automatic polarity, reused
};

}  // namespace agarre::vision
