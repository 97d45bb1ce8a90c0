// Active sensing (thesis §7.3): an image sensor is told, one cycle late through a delayed
// connection, the window around the object found last cycle, and stamps it on its image as the
// part to process. Shared by the vision sensors.
#pragma once

#include <opencv2/core.hpp>

#include "agarre/ports.hpp"
#include "agarre/types/image.hpp"

namespace agarre::vision {

// The requested window clipped to an image of `size`; empty (= the whole image) when nothing was
// requested, or when the request lies entirely off the image (the object was lost: look everywhere).
inline cv::Rect requested_window(const Input<cv::Rect>& roi, cv::Size size) {
  const cv::Rect* requested = roi.get();
  if (requested == nullptr) return {};
  return *requested & cv::Rect(cv::Point(0, 0), size);
}

}  // namespace agarre::vision
