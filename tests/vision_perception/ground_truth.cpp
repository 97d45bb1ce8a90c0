#include "ground_truth.hpp"

#include <algorithm>
#include <cmath>

#include <opencv2/imgproc.hpp>

namespace agarre::vision::test {

void fill_disk(cv::Mat& image, cv::Point2d centre, double radius, std::uint8_t value) {
  fill_ellipse(image, centre, radius, radius, 0.0, value);
}

void fill_ellipse(cv::Mat& image, cv::Point2d centre, double semi_major, double semi_minor, double angle_rad,
                  std::uint8_t value) {
  const double c = std::cos(angle_rad);
  const double s = std::sin(angle_rad);
  for (int v = 0; v < image.rows; ++v) {
    for (int u = 0; u < image.cols; ++u) {
      const double du = u - centre.x;
      const double dv = v - centre.y;
      const double along = (du * c + dv * s) / semi_major;   // along the major axis
      const double across = (-du * s + dv * c) / semi_minor;
      if (along * along + across * across <= 1.0) image.at<std::uint8_t>(v, u) = value;
    }
  }
}

void fill_rect(cv::Mat& image, cv::Rect rect, std::uint8_t value) { image(rect).setTo(value); }

void add_noise(cv::Mat& grey, double sigma, std::uint64_t seed) {
  cv::Mat noise(grey.size(), CV_32FC1);
  cv::RNG rng(seed);
  rng.fill(noise, cv::RNG::NORMAL, 0.0, sigma);
  cv::Mat sum;
  grey.convertTo(sum, CV_32FC1);
  sum += noise;
  sum.convertTo(grey, CV_8UC1);  // rounds and saturates
}

cv::Mat component_at(const cv::Mat& binary, cv::Point pixel) {
  cv::Mat labels;
  cv::connectedComponents(binary, labels, 8, CV_32S);
  return labels == labels.at<int>(pixel);
}

bool same_cycle(const std::vector<cv::Point2d>& ours, const std::vector<cv::Point>& theirs) {
  const std::size_t n = theirs.size();
  if (ours.size() != n || n == 0) return false;
  const auto equal = [](const cv::Point2d& a, const cv::Point& b) { return a.x == b.x && a.y == b.y; };
  for (std::size_t start = 0; start < n; ++start) {
    if (!equal(ours[0], theirs[start])) continue;
    bool forwards = true;
    bool backwards = true;
    for (std::size_t i = 0; i < n && (forwards || backwards); ++i) {
      forwards = forwards && equal(ours[i], theirs[(start + i) % n]);
      backwards = backwards && equal(ours[i], theirs[(start + n - i) % n]);
    }
    if (forwards || backwards) return true;
  }
  return false;
}

std::vector<cv::Point> pixels_of(const Contour& contour) {
  std::vector<cv::Point> pixels;
  pixels.reserve(contour.points.size());
  for (const auto& p : contour.points) pixels.emplace_back(static_cast<int>(std::lround(p.x)), static_cast<int>(std::lround(p.y)));
  return pixels;
}

}  // namespace agarre::vision::test
