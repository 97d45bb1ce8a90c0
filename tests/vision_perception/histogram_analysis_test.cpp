// The histogram-valley analysis (thesis §4.2.1) on hand-made histograms: where the modes and
// the valley are, and each reason for "not bimodal".
#include <array>
#include <cmath>

#include <catch2/catch.hpp>

#include "agarre/vision/histogram_valley_binarizer.hpp"

using namespace agarre::vision;

namespace {

using Histogram = std::array<double, 256>;

void add_gaussian(Histogram& h, double mean, double sigma, double pixels) {
  for (int i = 0; i < 256; ++i) {
    const double z = (i - mean) / sigma;
    h[static_cast<std::size_t>(i)] += pixels * std::exp(-0.5 * z * z) / (sigma * std::sqrt(2.0 * CV_PI));
  }
}

HistogramAnalysis analyse(const Histogram& h, HistogramValleyParams params = {}) {
  HistogramAnalysis analysis;
  analyse_histogram(h, params, analysis);
  return analysis;
}

}  // namespace

TEST_CASE("two separated modes give the valley between them as the threshold", "[histogram]") {
  Histogram h{};
  add_gaussian(h, 60.0, 6.0, 20000.0);
  add_gaussian(h, 190.0, 8.0, 80000.0);
  const HistogramAnalysis a = analyse(h);
  REQUIRE(a.status == BinarizationStatus::ok);
  CHECK(a.reason.empty());
  CHECK(a.dark_mode == 60);
  CHECK(a.bright_mode == 190);
  // The valley lies where the two tails cross, well away from both modes.
  CHECK(a.valley > 60 + 3 * 6);
  CHECK(a.valley < 190 - 3 * 8);
  CHECK(a.valley_ratio < 1e-6);
  CHECK(a.second_mode_fraction == Approx(0.2).epsilon(1e-3));
}

TEST_CASE("a flat empty stretch between two grey levels puts the threshold in its middle", "[histogram]") {
  Histogram h{};
  h[50] = 1000.0;
  h[200] = 3000.0;
  const HistogramAnalysis a = analyse(h);  // smoothing spreads each level over +-6 bins
  REQUIRE(a.status == BinarizationStatus::ok);
  CHECK(a.dark_mode == 50);
  CHECK(a.bright_mode == 200);
  CHECK(a.valley == (50 + 7 + 200 - 7) / 2);
}

TEST_CASE("a mode at the end of the range (saturated black) is found", "[histogram]") {
  Histogram h{};
  add_gaussian(h, 0.0, 3.0, 100000.0);
  add_gaussian(h, 180.0, 5.0, 10000.0);
  const HistogramAnalysis a = analyse(h);
  REQUIRE(a.status == BinarizationStatus::ok);
  CHECK(a.dark_mode == 0);
  CHECK(a.bright_mode == 180);
  CHECK(a.valley > 15);
  CHECK(a.valley < 165);
}

TEST_CASE("a bump on the flank of the first mode is not taken for the second mode", "[histogram]") {
  Histogram h{};
  add_gaussian(h, 50.0, 5.0, 100000.0);
  h[62] += 300.0;  // a local maximum, but hardly prominent
  add_gaussian(h, 200.0, 5.0, 5000.0);
  HistogramValleyParams raw;
  raw.smoothing_sigma_bins = 0.0;
  const HistogramAnalysis a = analyse(h, raw);
  REQUIRE(a.status == BinarizationStatus::ok);
  CHECK(a.dark_mode == 50);
  CHECK(a.bright_mode == 200);
}

TEST_CASE("a single grey level is not bimodal", "[histogram]") {
  Histogram h{};
  h[77] = 5000.0;
  const HistogramAnalysis a = analyse(h);
  CHECK(a.status == BinarizationStatus::single_grey_level);
  CHECK(a.reason == "not bimodal: every pixel has grey level 77");
}

TEST_CASE("one mode only is not bimodal", "[histogram]") {
  Histogram h{};
  add_gaussian(h, 128.0, 20.0, 100000.0);
  const HistogramAnalysis a = analyse(h);
  CHECK(a.status == BinarizationStatus::one_mode);
  CHECK(a.reason == "not bimodal: the histogram has a single mode, at grey level 128");
}

TEST_CASE("a second mode with too few pixels is not an object", "[histogram]") {
  Histogram h{};
  add_gaussian(h, 100.0, 10.0, 99950.0);
  h[200] = 50.0;  // 0.05 % of the pixels
  const HistogramAnalysis a = analyse(h);
  CHECK(a.status == BinarizationStatus::one_mode);
  CHECK(a.second_mode_fraction == Approx(0.0005).epsilon(1e-6));
  CHECK(a.reason ==
        "not bimodal: one mode only, at grey level 100; the second, at grey level 200, holds 0.05% of the "
        "pixels and at least 0.10% are needed (min_mode_fraction)");
}

TEST_CASE("modes closer than min_mode_separation are refused", "[histogram]") {
  Histogram h{};
  add_gaussian(h, 100.0, 1.5, 50000.0);
  add_gaussian(h, 110.0, 1.5, 40000.0);
  const HistogramAnalysis a = analyse(h);
  CHECK(a.status == BinarizationStatus::modes_too_close);
  CHECK(a.dark_mode == 100);
  CHECK(a.bright_mode == 110);
  CHECK(a.reason ==
        "not bimodal: the modes at grey levels 100 and 110 are 10 levels apart and at least 16 are needed "
        "(min_mode_separation)");
  HistogramValleyParams lenient;
  lenient.min_mode_separation = 8;
  CHECK(analyse(h, lenient).status == BinarizationStatus::ok);
}

TEST_CASE("a valley that does not dip deep enough is refused", "[histogram]") {
  Histogram h{};
  h[100] = 1000.0;
  for (int i = 101; i < 140; ++i) h[static_cast<std::size_t>(i)] = 800.0;
  h[140] = 1000.0;
  HistogramValleyParams raw;
  raw.smoothing_sigma_bins = 0.0;
  const HistogramAnalysis a = analyse(h, raw);
  CHECK(a.status == BinarizationStatus::valley_too_shallow);
  CHECK(a.valley == 120);
  CHECK(a.valley_ratio == Approx(0.8));
  CHECK(a.reason ==
        "not bimodal: between the modes at grey levels 100 and 140 the histogram only dips to 80.0% of the "
        "lower mode (at grey level 120) and at most 50.0% is allowed (max_valley_ratio)");
  raw.max_valley_ratio = 0.9;
  CHECK(analyse(h, raw).status == BinarizationStatus::ok);
}

TEST_CASE("overlapping broad modes are refused for their shallow valley", "[histogram]") {
  Histogram h{};
  add_gaussian(h, 80.0, 25.0, 50000.0);
  add_gaussian(h, 150.0, 25.0, 50000.0);  // 2.8 standard deviations apart
  const HistogramAnalysis a = analyse(h);
  CHECK(a.status == BinarizationStatus::valley_too_shallow);
  CHECK(a.valley_ratio > 0.5);
}

TEST_CASE("the histogram-valley parameters are checked", "[histogram]") {
  const auto with = [](auto change) {
    HistogramValleyParams p;
    change(p);
    return p;
  };
  CHECK_THROWS_WITH(HistogramValleyBinarizer(with([](auto& p) { p.max_valley_ratio = 1.5; })),
                    "max_valley_ratio must be in (0, 1], got 1.5");
  CHECK_THROWS_WITH(HistogramValleyBinarizer(with([](auto& p) { p.smoothing_sigma_bins = -1; })),
                    "smoothing_sigma_bins must be in [0, 32], got -1");
  CHECK_THROWS_WITH(HistogramValleyBinarizer(with([](auto& p) { p.min_mode_separation = 0; })),
                    "min_mode_separation must be in [1, 255], got 0");
  CHECK_THROWS_WITH(HistogramValleyBinarizer(with([](auto& p) { p.min_mode_fraction = 0.7; })),
                    "min_mode_fraction must be in [0, 0.5], got 0.7");
  CHECK_THROWS_WITH(HistogramValleyBinarizer({}, Polarity::automatic, 0), "max_pixels must be at least 1, got 0");
}
