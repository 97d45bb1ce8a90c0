// Gaussian smoothing of a closed contour (thesis §4.2.2): each coordinate is convolved, along
// the contour, with a Gaussian of the given sigma, wrapping round the closed list.
#pragma once

#include <span>
#include <vector>

#include <opencv2/core/types.hpp>

namespace agarre::vision {

class ContourSmoother {
 public:
  // sigma in contour points (0 copies the points unchanged); throws std::invalid_argument
  // unless 0 <= sigma <= 64.
  explicit ContourSmoother(double sigma);

  double sigma() const { return sigma_; }
  // Smooths the closed contour `raw` into `smoothed` (same number of points; its capacity is
  // reused). Contours shorter than the kernel wrap round several times, as a circular
  // convolution of a periodic signal does.
  void smooth(std::span<const cv::Point> raw, std::vector<cv::Point2d>& smoothed) const;

 private:
  double sigma_;
  int radius_;                  // the kernel covers [-radius, radius], radius = ceil(3 sigma)
  std::vector<double> weights_; // 2 * radius + 1 normalised Gaussian weights
};

}  // namespace agarre::vision
