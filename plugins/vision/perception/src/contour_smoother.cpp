// Written by hand because OpenCV's filters refuse BORDER_WRAP (filter.dispatch.cpp asserts
// columnBorderType != BORDER_WRAP), and padding each contour with cv::copyMakeBorder would
// allocate per contour and still fail for contours shorter than the kernel.
#include "agarre/vision/contour_smoother.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <stdexcept>

#include <opencv2/imgproc.hpp>

namespace agarre::vision {

ContourSmoother::ContourSmoother(double sigma) : sigma_(sigma), radius_(0) {
  if (!(sigma >= 0.0 && sigma <= 64.0)) {
    std::ostringstream message;
    message << "smoothing_sigma must be in [0, 64] contour points, got " << sigma;
    throw std::invalid_argument(message.str());
  }
  if (sigma == 0.0) return;
  radius_ = static_cast<int>(std::ceil(3.0 * sigma));
  const cv::Mat kernel = cv::getGaussianKernel(2 * radius_ + 1, sigma, CV_64F);
  weights_.assign(kernel.ptr<double>(), kernel.ptr<double>() + kernel.total());
}

void ContourSmoother::smooth(std::span<const cv::Point> raw, std::vector<cv::Point2d>& smoothed) const {
  const int n = static_cast<int>(raw.size());
  smoothed.resize(raw.size());
  if (radius_ == 0 || n < 2) {
    for (int i = 0; i < n; ++i) smoothed[static_cast<std::size_t>(i)] = cv::Point2d(raw[static_cast<std::size_t>(i)]);
    return;
  }
  const auto at = [&](int index) -> const cv::Point& { return raw[static_cast<std::size_t>(index)]; };
  const auto wrapped = [&](int i) {
    double u = 0.0;
    double v = 0.0;
    for (int k = -radius_; k <= radius_; ++k) {
      const int j = ((i + k) % n + n) % n;
      const double w = weights_[static_cast<std::size_t>(k + radius_)];
      u += w * at(j).x;
      v += w * at(j).y;
    }
    return cv::Point2d(u, v);
  };
  // Away from the ends no index wraps: the loop needs no modulo (the hot path).
  const int inner_first = std::min(radius_, n);
  const int inner_last = n - radius_;  // exclusive
  for (int i = 0; i < inner_first; ++i) smoothed[static_cast<std::size_t>(i)] = wrapped(i);
  for (int i = inner_first; i < inner_last; ++i) {
    double u = 0.0;
    double v = 0.0;
    const cv::Point* window = &raw[static_cast<std::size_t>(i - radius_)];
    for (int k = 0; k <= 2 * radius_; ++k) {
      const double w = weights_[static_cast<std::size_t>(k)];
      u += w * window[k].x;
      v += w * window[k].y;
    }
    smoothed[static_cast<std::size_t>(i)] = cv::Point2d(u, v);
  }
  for (int i = std::max(inner_first, inner_last); i < n; ++i) smoothed[static_cast<std::size_t>(i)] = wrapped(i);
}

}  // namespace agarre::vision
