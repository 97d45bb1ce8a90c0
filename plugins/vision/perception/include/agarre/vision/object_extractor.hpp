// Object extraction (thesis §4.2.2, §4.2.4, §4.5): from a binary image, every object's
// external contour and the contours of its holes, smoothed, m-sampled and clockwise, with the
// silhouette's moments; optionally inside a region of interest (active sensing, §7.3).
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include <opencv2/core/mat.hpp>

#include "agarre/vision/contour_smoother.hpp"
#include "agarre/vision/image_limits.hpp"
#include "agarre/vision/object_description.hpp"

namespace agarre::vision {

struct ExtractionParams {
  // Gaussian smoothing of each contour, in contour points (0: the raw pixel chain). One
  // point removes the staircase of the 8-connected pixel chain while moving corners by
  // less than a pixel.
  double smoothing_sigma = 1.0;
  // m-sampling: every m-th contour point is a reference point (the thesis uses 3).
  int m = 3;
  // Objects with fewer silhouette pixels are dropped: binarization noise leaves specks of a
  // few pixels, while a graspable object covers hundreds; 5x5 is also the smallest square
  // whose m-sampled contour (m = 3) is still a polygon of more than four reference points.
  double min_object_area_px = 25.0;
  // Holes enclosing fewer background pixels are dropped (the silhouette then includes them):
  // pepper noise inside an object would otherwise add contours no finger fits into.
  double min_hole_area_px = 9.0;
  std::int64_t max_pixels = default_max_pixels;
};

enum class ExtractionStatus {
  ok,
  no_object,          // nothing of at least min_object_area_px in the searched region
  object_everywhere,  // every pixel of the region is object: no background to separate
  empty_image,
  wrong_type,
  too_large,
  roi_outside_image,
};

struct ExtractionResult {
  bool ok = false;
  ExtractionStatus status = ExtractionStatus::ok;
  std::string reason;  // empty when ok
};

// Objects are the 8-connected components of non-zero pixels (cv::findContours with
// RETR_CCOMP); holes are the 4-connected background regions they enclose. An object inside
// another's hole is an object of its own. Contours are the chains of the boundary pixels'
// centres (CHAIN_APPROX_NONE), reversed where needed to run clockwise and rotated to start at
// their first pixel in raster order; holes come in raster order of their first pixels.
//
// Not thread-safe (it reuses its buffers); use one extractor per image stream.
class ObjectExtractor final {
 public:
  // Throws std::invalid_argument naming the parameter when a value is out of range.
  explicit ObjectExtractor(ExtractionParams params = {});
  ObjectExtractor(const ObjectExtractor&) = delete;
  ObjectExtractor& operator=(const ObjectExtractor&) = delete;

  // `binary` is CV_8UC1, non-zero for object pixels. `objects` is overwritten (its buffers
  // are reused). When the status is not ok, objects.objects is empty.
  ExtractionResult extract(const cv::Mat& binary, ObjectList& objects);
  // Only the part of `binary` inside `roi` (clipped to the image) is searched; coordinates
  // are still full-image pixels, and objects cut by the window's edge touch the border.
  ExtractionResult extract(const cv::Mat& binary, const cv::Rect& roi, ObjectList& objects);

  const ExtractionParams& params() const { return params_; }

 private:
  bool describe(std::size_t external, const cv::Rect& region, ObjectDescription& object);

  ExtractionParams params_;
  ContourSmoother smoother_;
  // Reused between calls: no allocation in steady state besides OpenCV's own.
  std::vector<std::vector<cv::Point>> raw_contours_;
  std::vector<cv::Vec4i> hierarchy_;
  std::vector<std::size_t> externals_;                // top-level contours, in raster order
  std::vector<std::size_t> holes_;                    // kept holes of the current object
  std::vector<std::vector<cv::Point>> object_contours_;  // the current object, oriented
  cv::Mat mask_;  // silhouette of a one-pixel-wide object (the rare fallback)
};

}  // namespace agarre::vision
