// Side-by-side composition: each image is converted straight into its cell of the output,
// so no intermediate image is made.
#include "agarre/vision/side_by_side.hpp"

#include <algorithm>
#include <stdexcept>
#include <string>

#include "agarre/vision/drawing.hpp"

namespace agarre::vision {

namespace {
bool supported(const cv::Mat& image) {
  return image.type() == CV_8UC1 || image.type() == CV_8UC3 || image.type() == CV_8UC4;
}
}  // namespace

void side_by_side(std::span<const cv::Mat> images, int gap_px, cv::Mat& out, const cv::Scalar& background) {
  if (gap_px < 0) throw std::invalid_argument("side_by_side: gap_px must be >= 0, got " + std::to_string(gap_px));
  int width = 0;
  int height = 0;
  int count = 0;
  bool all_grey = true;
  for (std::size_t i = 0; i < images.size(); ++i) {
    const cv::Mat& image = images[i];
    if (image.empty()) continue;
    if (!supported(image))
      throw std::invalid_argument("side_by_side: image " + std::to_string(i) + " has unsupported type " +
                                  cv::typeToString(image.type()) + " (valid: CV_8UC1, CV_8UC3, CV_8UC4)");
    width += image.cols + (count > 0 ? gap_px : 0);
    height = std::max(height, image.rows);
    all_grey = all_grey && image.channels() == 1;
    ++count;
  }
  if (count == 0) {
    out.release();
    return;
  }
  out.create(height, width, all_grey ? CV_8UC1 : CV_8UC3);  // no-op when the size repeats
  out = background;
  int x = 0;
  for (const cv::Mat& image : images) {
    if (image.empty()) continue;
    cv::Mat cell = out(cv::Rect(x, 0, image.cols, image.rows));
    if (all_grey)
      image.copyTo(cell);
    else
      to_colour(image, cell);
    x += image.cols + gap_px;
  }
}

}  // namespace agarre::vision
