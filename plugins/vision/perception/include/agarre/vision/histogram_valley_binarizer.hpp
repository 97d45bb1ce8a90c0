// The thesis's binarization of bimodal images (§4.2.1, [93]): smooth the grey-level
// histogram, find its two dominant modes and the valley between them, threshold there; or
// say why the image is not bimodal instead of returning a meaningless threshold.
#pragma once

#include <array>
#include <span>
#include <string>

#include <opencv2/core/mat.hpp>

#include "agarre/vision/binarizer.hpp"

namespace agarre::vision {

struct HistogramValleyParams {
  // Gaussian smoothing of the 256-bin histogram, in grey levels (0: none). 2 levels remove
  // the comb of empty bins that contrast stretching and gamma leave, and the jitter of
  // sensor noise, while keeping modes the separation below requires well apart.
  double smoothing_sigma_bins = 2.0;
  // Modes closer than this (in grey levels) are refused: 16 levels is about 4 standard
  // deviations of the noise of a typical 8-bit camera (3-4 levels), below which the two
  // classes overlap too much for any threshold to separate them.
  int min_mode_separation = 16;
  // The smoothed histogram at the valley may be at most this fraction of the lower mode's
  // peak. For two equal Gaussian modes 0.5 means a separation of about 3.3 standard
  // deviations, halfway between a barely visible dip (2) and a clean split (5).
  double max_valley_ratio = 0.5;
  // The second mode must hold at least this fraction of the pixels: 0.1 % of a 640x480 image
  // is 307 pixels, a 17x17 object; anything smaller is a speck, not an object.
  double min_mode_fraction = 0.001;
};

// What the analysis of one histogram found.
struct HistogramAnalysis {
  BinarizationStatus status = BinarizationStatus::ok;  // ok, or why it is not bimodal
  std::string reason;                                  // empty when ok
  int dark_mode = -1;     // grey levels of the two dominant modes (-1 when not found)
  int bright_mode = -1;
  int valley = -1;        // the threshold: levels <= valley are the dark class
  double valley_ratio = 0.0;         // smoothed height at the valley / the lower mode's height
  double second_mode_fraction = 0.0; // pixels on the second mode's side of the valley / all
  std::array<double, 256> smoothed{};  // the smoothed histogram (pixel counts)
};

// Analyses a histogram of pixel counts per grey level. The first mode is the highest peak;
// the second is the peak of greatest prominence (its height above the highest valley that
// separates it from a higher peak), so that bumps on the flank of the first mode do not count.
void analyse_histogram(std::span<const double, 256> counts, const HistogramValleyParams& params,
                       HistogramAnalysis& analysis);

class HistogramValleyBinarizer final : public Binarizer {
 public:
  // Throws std::invalid_argument naming the parameter when a value is out of range.
  explicit HistogramValleyBinarizer(HistogramValleyParams params = {},
                                    Polarity polarity = Polarity::automatic,
                                    std::int64_t max_pixels = default_max_pixels);

  std::string_view method() const override { return "histogram_valley"; }
  const HistogramValleyParams& params() const { return params_; }
  // The analysis of the last image (after a binarization that reached the histogram).
  const HistogramAnalysis& last_analysis() const { return analysis_; }

 private:
  BinarizationResult binarize_grey(const cv::Mat& grey, cv::Mat& binary) override;

  HistogramValleyParams params_;
  HistogramAnalysis analysis_;
  cv::Mat histogram_;                 // calcHist output, reused
  std::array<double, 256> counts_{};
};

}  // namespace agarre::vision
