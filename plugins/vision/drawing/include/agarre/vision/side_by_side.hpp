// Side-by-side composition of several views (the stereo pair of the thesis's global viewer,
// §6.6) into one image.
#pragma once

#include <span>

#include <opencv2/core/mat.hpp>
#include <opencv2/core/types.hpp>

namespace agarre::vision {

// Places `images` left to right, `gap_px` apart, top-aligned, into `out` (reused when its
// size and type repeat). Images are 8-bit grey, BGR or BGRA and may differ in size; the
// output is grey when every image is grey, BGR otherwise, as tall as the tallest image, and
// `background` fills the gaps and below shorter images. Empty images are skipped; with none
// left `out` is released. Throws std::invalid_argument for another image type or gap_px < 0.
void side_by_side(std::span<const cv::Mat> images, int gap_px, cv::Mat& out,
                  const cv::Scalar& background = cv::Scalar::all(64));

}  // namespace agarre::vision
