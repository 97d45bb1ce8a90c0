// Histogram-valley binarization (thesis §4.2.1).
#include "agarre/vision/histogram_valley_binarizer.hpp"

#include <algorithm>
#include <cmath>
#include <iomanip>
#include <limits>
#include <numeric>
#include <optional>
#include <sstream>
#include <stdexcept>

#include <opencv2/imgproc.hpp>

#include "image_checks.hpp"

namespace agarre::vision {

namespace {

constexpr int levels = 256;

struct Mode {
  int level = -1;         // centre of the peak's plateau
  int first = -1;         // the plateau
  int last = -1;
  double height = 0.0;
  double prominence = 0.0;
};

// The lowest point on the way from the plateau [first, last] to higher or equal ground in
// direction `step`; nullopt when the edge of the histogram comes first.
std::optional<double> col_towards(const std::array<double, levels>& h, int first, int last, int step) {
  const double height = h[static_cast<std::size_t>(first)];
  double lowest = height;
  for (int x = step < 0 ? first - 1 : last + 1; x >= 0 && x < levels; x += step) {
    const double value = h[static_cast<std::size_t>(x)];
    if (value >= height) return lowest;
    lowest = std::min(lowest, value);
  }
  return std::nullopt;
}

std::string percent(double fraction) {
  std::ostringstream out;
  out << std::fixed << std::setprecision(fraction < 0.01 ? 2 : 1) << 100.0 * fraction << "%";
  return out.str();
}

void check_param(bool valid, const char* name, double value, const char* range) {
  if (!valid) {
    std::ostringstream out;
    out << name << " must be in " << range << ", got " << value;
    throw std::invalid_argument(out.str());
  }
}

}  // namespace

void analyse_histogram(std::span<const double, 256> counts, const HistogramValleyParams& params,
                       HistogramAnalysis& analysis) {
  analysis.status = BinarizationStatus::ok;
  analysis.reason.clear();
  analysis.dark_mode = analysis.bright_mode = analysis.valley = -1;
  analysis.valley_ratio = analysis.second_mode_fraction = 0.0;

  const double total = std::accumulate(counts.begin(), counts.end(), 0.0);
  const auto occupied = std::count_if(counts.begin(), counts.end(), [](double c) { return c > 0.0; });
  if (occupied <= 1) {
    const auto level = std::find_if(counts.begin(), counts.end(), [](double c) { return c > 0.0; }) - counts.begin();
    analysis.status = BinarizationStatus::single_grey_level;
    analysis.reason = occupied == 0 ? std::string("not bimodal: the histogram is empty")
                                    : detail::single_grey_level_message(static_cast<int>(level));
    return;
  }

  auto& h = analysis.smoothed;
  if (params.smoothing_sigma_bins > 0.0) {
    const int radius = static_cast<int>(std::ceil(3.0 * params.smoothing_sigma_bins));
    const cv::Mat source(1, levels, CV_64F, const_cast<double*>(counts.data()));
    cv::Mat smoothed(1, levels, CV_64F, h.data());
    cv::GaussianBlur(source, smoothed, cv::Size(2 * radius + 1, 1), params.smoothing_sigma_bins, 0.0,
                     cv::BORDER_REFLECT_101);
  } else {
    std::copy(counts.begin(), counts.end(), h.begin());
  }

  // Local maxima, plateaus included (flat tops appear where the smoothed counts saturate).
  std::array<Mode, levels / 2 + 1> modes;
  std::size_t mode_count = 0;
  for (int i = 0; i < levels;) {
    int j = i;
    while (j + 1 < levels && h[static_cast<std::size_t>(j) + 1] == h[static_cast<std::size_t>(i)]) ++j;
    const double v = h[static_cast<std::size_t>(i)];
    const bool left_lower = i == 0 || h[static_cast<std::size_t>(i) - 1] < v;
    const bool right_lower = j == levels - 1 || h[static_cast<std::size_t>(j) + 1] < v;
    if (v > 0.0 && left_lower && right_lower) modes[mode_count++] = Mode{(i + j) / 2, i, j, v, 0.0};
    i = j + 1;
  }
  const auto all_modes = std::span(modes).first(mode_count);
  const auto first = std::max_element(all_modes.begin(), all_modes.end(),
                                      [](const Mode& a, const Mode& b) { return a.height < b.height; });
  const Mode* second = nullptr;
  for (auto it = all_modes.begin(); it != all_modes.end(); ++it) {
    if (it == first) continue;
    const auto left = col_towards(h, it->first, it->last, -1);
    const auto right = col_towards(h, it->first, it->last, +1);
    const double key_col = std::max(left.value_or(-1.0), right.value_or(-1.0));
    it->prominence = key_col < 0.0 ? it->height : it->height - key_col;
    if (second == nullptr || it->prominence > second->prominence ||
        (it->prominence == second->prominence && it->height > second->height)) {
      second = &*it;
    }
  }
  if (second == nullptr) {
    analysis.status = BinarizationStatus::one_mode;
    analysis.reason = "not bimodal: the histogram has a single mode, at grey level " + std::to_string(first->level);
    return;
  }

  const int low = std::min(first->level, second->level);
  const int high = std::max(first->level, second->level);
  analysis.dark_mode = low;
  analysis.bright_mode = high;
  // The valley: the middle of the first flat stretch at the minimum between the modes (wide
  // stretches of empty bins are common between the two grey levels of synthetic images).
  const auto between = std::span(h).subspan(static_cast<std::size_t>(low), static_cast<std::size_t>(high - low + 1));
  const double floor = *std::min_element(between.begin(), between.end());
  const double tolerance = 1e-12 * first->height;
  int valley_first = low;
  while (h[static_cast<std::size_t>(valley_first)] > floor + tolerance) ++valley_first;
  int valley_last = valley_first;
  while (valley_last + 1 <= high && h[static_cast<std::size_t>(valley_last) + 1] <= floor + tolerance) ++valley_last;
  analysis.valley = (valley_first + valley_last) / 2;

  const auto split = static_cast<std::size_t>(analysis.valley) + 1;
  const double second_side = second->level > analysis.valley
                                 ? std::accumulate(counts.begin() + static_cast<std::ptrdiff_t>(split), counts.end(), 0.0)
                                 : std::accumulate(counts.begin(), counts.begin() + static_cast<std::ptrdiff_t>(split), 0.0);
  analysis.second_mode_fraction = second_side / total;
  analysis.valley_ratio = floor / std::min(first->height, second->height);

  if (analysis.second_mode_fraction < params.min_mode_fraction) {
    analysis.status = BinarizationStatus::one_mode;
    analysis.reason = "not bimodal: one mode only, at grey level " + std::to_string(first->level) +
                      "; the second, at grey level " + std::to_string(second->level) + ", holds " +
                      percent(analysis.second_mode_fraction) + " of the pixels and at least " +
                      percent(params.min_mode_fraction) + " are needed (min_mode_fraction)";
  } else if (high - low < params.min_mode_separation) {
    analysis.status = BinarizationStatus::modes_too_close;
    analysis.reason = "not bimodal: the modes at grey levels " + std::to_string(low) + " and " +
                      std::to_string(high) + " are " + std::to_string(high - low) +
                      " levels apart and at least " + std::to_string(params.min_mode_separation) +
                      " are needed (min_mode_separation)";
  } else if (analysis.valley_ratio > params.max_valley_ratio) {
    analysis.status = BinarizationStatus::valley_too_shallow;
    analysis.reason = "not bimodal: between the modes at grey levels " + std::to_string(low) + " and " +
                      std::to_string(high) + " the histogram only dips to " + percent(analysis.valley_ratio) +
                      " of the lower mode (at grey level " + std::to_string(analysis.valley) + ") and at most " +
                      percent(params.max_valley_ratio) + " is allowed (max_valley_ratio)";
  }
}

HistogramValleyBinarizer::HistogramValleyBinarizer(HistogramValleyParams params, Polarity polarity,
                                                   std::int64_t max_pixels)
    : Binarizer(polarity, max_pixels), params_(params) {
  check_param(params.smoothing_sigma_bins >= 0.0 && params.smoothing_sigma_bins <= 32.0,
              "smoothing_sigma_bins", params.smoothing_sigma_bins, "[0, 32]");
  check_param(params.min_mode_separation >= 1 && params.min_mode_separation <= 255, "min_mode_separation",
              params.min_mode_separation, "[1, 255]");
  check_param(params.max_valley_ratio > 0.0 && params.max_valley_ratio <= 1.0, "max_valley_ratio",
              params.max_valley_ratio, "(0, 1]");
  check_param(params.min_mode_fraction >= 0.0 && params.min_mode_fraction <= 0.5, "min_mode_fraction",
              params.min_mode_fraction, "[0, 0.5]");
}

BinarizationResult HistogramValleyBinarizer::binarize_grey(const cv::Mat& grey, cv::Mat& binary) {
  const int channel = 0;
  const int bins = levels;
  const float range[] = {0.0f, 256.0f};
  const float* ranges[] = {range};
  cv::calcHist(&grey, 1, &channel, cv::noArray(), histogram_, 1, &bins, ranges);
  for (int i = 0; i < levels; ++i) counts_[static_cast<std::size_t>(i)] = histogram_.at<float>(i);

  analyse_histogram(counts_, params_, analysis_);
  if (analysis_.status != BinarizationStatus::ok) return failure(analysis_.status, analysis_.reason);

  const auto threshold = static_cast<std::size_t>(analysis_.valley);
  const double bright = std::accumulate(counts_.begin() + static_cast<std::ptrdiff_t>(threshold) + 1, counts_.end(), 0.0);
  const Polarity applied = resolve_polarity(static_cast<std::int64_t>(bright), static_cast<std::int64_t>(grey.total()));
  cv::threshold(grey, binary, analysis_.valley, 255,
                applied == Polarity::light_objects ? cv::THRESH_BINARY : cv::THRESH_BINARY_INV);
  return success(analysis_.valley, applied);
}

}  // namespace agarre::vision
