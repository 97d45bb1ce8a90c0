// Synthetic images with exactly known pixel sets, for checking the perception against
// ground truth: shapes are drawn by testing each pixel centre, not by OpenCV's rasterizer.
#pragma once

#include <cstdint>
#include <vector>

#include <opencv2/core.hpp>

#include "agarre/vision/object_description.hpp"

namespace agarre::vision::test {

// Sets the pixels whose centres are in the shape to `value`.
void fill_disk(cv::Mat& image, cv::Point2d centre, double radius, std::uint8_t value);
void fill_ellipse(cv::Mat& image, cv::Point2d centre, double semi_major, double semi_minor, double angle_rad,
                  std::uint8_t value);
// Pixels u0..u0+width-1, v0..v0+height-1.
void fill_rect(cv::Mat& image, cv::Rect rect, std::uint8_t value);

// Adds Gaussian noise of the given standard deviation (grey levels), saturating, seeded.
void add_noise(cv::Mat& grey, double sigma, std::uint64_t seed);

// The 8-connected component of `binary` holding `pixel`, as a 0/255 mask.
cv::Mat component_at(const cv::Mat& binary, cv::Point pixel);

// True when the chain `ours` is `theirs` read from some start, forwards or backwards.
bool same_cycle(const std::vector<cv::Point2d>& ours, const std::vector<cv::Point>& theirs);

// The raw points of a contour extracted with smoothing_sigma = 0, as integers.
std::vector<cv::Point> pixels_of(const Contour& contour);

}  // namespace agarre::vision::test
