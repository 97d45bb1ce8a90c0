// Image binarization (thesis §4.2.1): the interface shared by the histogram-valley, Otsu and
// adaptive binarizers, so that a task swaps one for another.
#pragma once

#include <cstdint>
#include <string>
#include <string_view>

#include <opencv2/core/mat.hpp>

#include "agarre/vision/image_limits.hpp"

namespace agarre::vision {

// Which side of the threshold the objects are on.
enum class Polarity {
  dark_objects,   // dark objects on a light background
  light_objects,  // light objects on a dark background
  automatic,      // the class with fewer pixels is the object (ties: dark objects); set the
                  // polarity explicitly when an object may fill more than half the view
};

enum class BinarizationStatus {
  ok,
  empty_image,
  wrong_type,
  too_large,
  roi_outside_image,
  single_grey_level,   // every pixel has the same grey level
  one_mode,            // not bimodal: no second mode worth the name
  modes_too_close,     // not bimodal: the two modes are too close to separate
  valley_too_shallow,  // not bimodal: the histogram does not dip enough between the modes
};

struct BinarizationResult {
  bool ok = false;
  // The global threshold: grey levels above it are the bright class, the others the dark
  // class. NaN for the adaptive binarizer, whose threshold changes across the image.
  double threshold = 0.0;
  std::string reason;  // why it failed, as a sentence; empty when ok
  BinarizationStatus status = BinarizationStatus::ok;
  Polarity polarity = Polarity::dark_objects;  // the polarity applied (resolved when automatic)
};

// Accepts 8-bit grey images (CV_8UC1) and 8-bit colour (CV_8UC3 BGR, CV_8UC4 BGRA, the order
// cv::imread and cv::VideoCapture deliver), which it converts to grey. Deeper images
// (16-bit, float) are refused: the sensor's bit depth, which the right scaling depends on,
// is not in the image type, and a guessed scale would silently move the threshold.
//
// The binary image is CV_8UC1 of the input's size: 255 for object pixels, 0 for background.
// It is reallocated only when its size or type differs, so a reused buffer costs no
// allocation in steady state. With a region of interest only that part is written; the rest
// keeps its previous content (zero when the buffer was just allocated).
class Binarizer {
 public:
  virtual ~Binarizer() = default;
  Binarizer(const Binarizer&) = delete;
  Binarizer& operator=(const Binarizer&) = delete;

  BinarizationResult binarize(const cv::Mat& image, cv::Mat& binary);
  // Binarizes the part of `image` inside `roi` (clipped to the image), from that part's
  // statistics only. Fails with roi_outside_image when they do not overlap.
  BinarizationResult binarize(const cv::Mat& image, cv::Mat& binary, const cv::Rect& roi);

  Polarity polarity() const { return polarity_; }
  virtual std::string_view method() const = 0;

 protected:
  Binarizer(Polarity polarity, std::int64_t max_pixels);

  // `grey` is the 8-bit single-channel region to binarize; `binary` the CV_8UC1 view of the
  // same size to write into.
  virtual BinarizationResult binarize_grey(const cv::Mat& grey, cv::Mat& binary) = 0;

  static BinarizationResult failure(BinarizationStatus status, std::string reason);
  static BinarizationResult success(double threshold, Polarity applied);
  // The polarity to apply when `bright_pixels` of `total_pixels` lie above the threshold.
  Polarity resolve_polarity(std::int64_t bright_pixels, std::int64_t total_pixels) const;

 private:
  Polarity polarity_;
  std::int64_t max_pixels_;
  cv::Mat grey_buffer_;  // colour-to-grey conversion, reused
};

}  // namespace agarre::vision
