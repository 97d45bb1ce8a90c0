// The MPEG-7 CE-Shape-1 silhouettes (the 700 images of data/mpeg7-dev, threshold > 0):
// every image yields an object whose contour and moments agree with OpenCV's own on the same
// mask, and the contour-length error of m-sampling (thesis §4.2.2, after Inesta) is measured.
// The images are loaded once; the whole test takes about a second.
#include <algorithm>
#include <cmath>
#include <filesystem>
#include <iomanip>
#include <iostream>
#include <numeric>
#include <sstream>

#include <catch2/catch.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "agarre/vision/histogram_valley_binarizer.hpp"
#include "agarre/vision/object_extractor.hpp"
#include "agarre/vision/object_selection.hpp"
#include "ground_truth.hpp"

using namespace agarre::vision;
using namespace agarre::vision::test;

namespace {

struct Silhouette {
  std::string name;
  cv::Mat grey;
};

const std::vector<Silhouette>& silhouettes() {
  static const std::vector<Silhouette> images = [] {
    std::vector<Silhouette> loaded;
    const std::filesystem::path folder = AGARRE_MPEG7_DIR;
    if (!std::filesystem::is_directory(folder)) return loaded;
    for (const auto& entry : std::filesystem::directory_iterator(folder)) {
      if (entry.path().extension() != ".png" && entry.path().extension() != ".gif") continue;
      loaded.push_back({entry.path().filename().string(), cv::imread(entry.path().string(), cv::IMREAD_GRAYSCALE)});
    }
    std::sort(loaded.begin(), loaded.end(), [](const auto& a, const auto& b) { return a.name < b.name; });
    return loaded;
  }();
  return images;
}

struct Summary {
  double mean = 0.0;
  double median = 0.0;
  double max = 0.0;
};

Summary summarise(std::vector<double> values) {
  Summary s;
  std::sort(values.begin(), values.end());
  s.mean = std::accumulate(values.begin(), values.end(), 0.0) / static_cast<double>(values.size());
  const std::size_t n = values.size();
  s.median = n % 2 ? values[n / 2] : 0.5 * (values[n / 2 - 1] + values[n / 2]);
  s.max = values.back();
  return s;
}

bool raster_less(const cv::Point& a, const cv::Point& b) { return a.y < b.y || (a.y == b.y && a.x < b.x); }

// Sorted copy, to compare hole contours as point sets.
std::vector<cv::Point> sorted(std::vector<cv::Point> points) {
  std::sort(points.begin(), points.end(), raster_less);
  return points;
}

void sort_sets(std::vector<std::vector<cv::Point>>& sets) {
  std::sort(sets.begin(), sets.end(), [](const auto& a, const auto& b) {
    return std::lexicographical_compare(a.begin(), a.end(), b.begin(), b.end(), raster_less);
  });
}

}  // namespace

TEST_CASE("MPEG-7 silhouettes: contours and moments agree with OpenCV's, and m-sampling lengths",
          "[mpeg7][m-sampling]") {
  const auto& images = silhouettes();
  INFO("dataset folder: " << AGARRE_MPEG7_DIR << " (data/mpeg7-dev of the repository)");
  REQUIRE(images.size() == 700);

  HistogramValleyBinarizer binarizer({}, Polarity::light_objects);
  ExtractionParams raw_params;  // raw pixel chains and every hole, to compare with OpenCV's
  raw_params.smoothing_sigma = 0.0;
  raw_params.min_hole_area_px = 0.0;
  ObjectExtractor raw_extractor(raw_params);
  ObjectExtractor default_extractor;  // sigma 1, m = 3, the default filters
  cv::Mat binary;
  ObjectList raw;
  ObjectList smoothed;
  std::vector<std::string> disagreements;
  std::vector<double> error_m3;
  std::vector<double> error_m4;
  std::vector<double> error_m3_smoothed;
  std::vector<double> error_m4_smoothed;
  double largest_shift_px = 0.0;
  std::size_t not_clockwise = 0;

  for (const Silhouette& image : images) {
    const auto disagree = [&](const std::string& what) { disagreements.push_back(image.name + ": " + what); };
    if (image.grey.empty()) {
      disagree("could not be read");
      continue;
    }
    const BinarizationResult binarized = binarizer.binarize(image.grey, binary);
    if (!binarized.ok) {
      disagree("binarization failed: " + binarized.reason);
      continue;
    }
    const cv::Mat mask = image.grey > 0;
    if (cv::countNonZero(binary != mask) != 0) disagree("binary image differs from grey > 0");
    const ExtractionResult extracted = raw_extractor.extract(binary, raw);
    if (!extracted.ok) {
      disagree("extraction failed: " + extracted.reason);
      continue;
    }
    const auto selected = select_object(raw, {SelectionCriterion::largest, false});
    if (!selected) {
      disagree("no object selected");
      continue;
    }
    const ObjectDescription& object = raw.objects[*selected];

    // OpenCV's own: the largest 8-connected component, its contours and its moments.
    cv::Mat labels;
    cv::Mat stats;
    cv::Mat centroids;
    const int count = cv::connectedComponentsWithStats(mask, labels, stats, centroids, 8, CV_32S);
    int largest = 1;
    for (int l = 2; l < count; ++l) {
      if (stats.at<int>(l, cv::CC_STAT_AREA) > stats.at<int>(largest, cv::CC_STAT_AREA)) largest = l;
    }
    const cv::Mat component = labels == largest;
    std::vector<std::vector<cv::Point>> contours;
    std::vector<cv::Vec4i> hierarchy;
    cv::findContours(mask, contours, hierarchy, cv::RETR_CCOMP, cv::CHAIN_APPROX_NONE);
    int outer = -1;
    for (std::size_t i = 0; i < contours.size(); ++i) {
      if (hierarchy[i][3] < 0 && labels.at<int>(contours[i][0]) == largest) outer = static_cast<int>(i);
    }
    std::vector<std::vector<cv::Point>> holes;
    for (int c = outer >= 0 ? hierarchy[static_cast<std::size_t>(outer)][2] : -1; c >= 0;
         c = hierarchy[static_cast<std::size_t>(c)][0]) {
      holes.push_back(sorted(contours[static_cast<std::size_t>(c)]));
    }
    sort_sets(holes);

    if (outer < 0 || !same_cycle(object.external().points, contours[static_cast<std::size_t>(outer)])) {
      disagree("external contour differs from findContours'");
    }
    std::vector<std::vector<cv::Point>> our_holes;
    for (const Contour& hole : object.holes()) our_holes.push_back(sorted(pixels_of(hole)));
    sort_sets(our_holes);
    if (our_holes != holes) disagree("holes differ from findContours' children");

    const cv::Moments expected = cv::moments(component, true);
    const SilhouetteMoments& m = object.moments;
    const double scale = expected.mu20 + expected.mu02;
    const auto close = [](double a, double b, double tolerance) { return std::abs(a - b) <= tolerance; };
    if (m.area_px2 != expected.m00 || m.area_px2 != stats.at<int>(largest, cv::CC_STAT_AREA)) disagree("area");
    if (!close(m.centroid.x, expected.m10 / expected.m00, 1e-9) || !close(m.centroid.y, expected.m01 / expected.m00, 1e-9)) {
      disagree("centroid");
    }
    if (!close(m.mu20, expected.mu20, 1e-9 * scale) || !close(m.mu11, expected.mu11, 1e-9 * scale) ||
        !close(m.mu02, expected.mu02, 1e-9 * scale)) {
      disagree("central moments");
    }
    const double cv_angle = 0.5 * std::atan2(2.0 * expected.mu11, expected.mu20 - expected.mu02);
    if (m.axes_defined && std::abs(std::remainder(m.min_inertia_angle_rad - cv_angle, CV_PI)) > 1e-9) {
      disagree("minimum-inertia angle");
    }
    const cv::Rect box(stats.at<int>(largest, cv::CC_STAT_LEFT), stats.at<int>(largest, cv::CC_STAT_TOP),
                       stats.at<int>(largest, cv::CC_STAT_WIDTH), stats.at<int>(largest, cv::CC_STAT_HEIGHT));
    if (object.bounding_box != box) disagree("bounding box");

    // m-sampling against the full contour, on the raw pixel chain and on the smoothed one.
    Contour sampled = object.external();
    const double full = closed_length(sampled.points);
    set_m_samples(sampled, 3);
    error_m3.push_back((reference_length(sampled) - full) / full);
    set_m_samples(sampled, 4);
    error_m4.push_back((reference_length(sampled) - full) / full);

    if (!default_extractor.extract(binary, smoothed).ok || smoothed.objects.size() == 0) {
      disagree("extraction with the defaults failed");
      continue;
    }
    const auto chosen = select_object(smoothed, {SelectionCriterion::largest, false});
    Contour smooth = smoothed.objects[*chosen].external();
    for (const ObjectDescription& o : smoothed.objects)
      for (const Contour& c : o.contours) not_clockwise += is_clockwise(c) ? 0 : 1;
    if (smooth.point_count() == object.external().point_count()) {
      for (int i = 0; i < smooth.point_count(); ++i) {
        largest_shift_px = std::max(largest_shift_px, cv::norm(smooth.points[static_cast<std::size_t>(i)] -
                                                               object.external().points[static_cast<std::size_t>(i)]));
      }
    } else {
      disagree("smoothing changed the number of points");
    }
    const double smooth_full = closed_length(smooth.points);
    error_m3_smoothed.push_back((reference_length(smooth) - smooth_full) / smooth_full);
    set_m_samples(smooth, 4);
    error_m4_smoothed.push_back((reference_length(smooth) - smooth_full) / smooth_full);
  }

  std::ostringstream report;
  for (const auto& d : disagreements) report << d << "\n";
  INFO(report.str());
  CHECK(disagreements.empty());
  CHECK(not_clockwise == 0);
  // A smoothed point is a weighted mean of points at most |k| steps (|k| sqrt 2 pixels) away.
  const cv::Mat kernel = cv::getGaussianKernel(7, 1.0, CV_64F);
  double shift_bound = 0.0;
  for (int k = -3; k <= 3; ++k) shift_bound += std::abs(k) * std::sqrt(2.0) * kernel.at<double>(k + 3);
  CHECK(largest_shift_px <= shift_bound);

  // Relative error (L_m - L_full) / L_full: chords are never longer than the path they cut.
  const auto table_row = [](const char* name, const std::vector<double>& errors) {
    std::vector<double> magnitude(errors.size());
    std::transform(errors.begin(), errors.end(), magnitude.begin(), [](double e) { return std::abs(e); });
    const Summary s = summarise(magnitude);
    std::ostringstream row;
    row << std::fixed << std::setprecision(2) << "| " << name << " | " << 100 * s.mean << " % | " << 100 * s.median
        << " % | " << 100 * s.max << " % |";
    return row.str();
  };
  std::cout << "m-sampling contour-length error |L_m - L_full| / L_full over " << error_m3.size()
            << " MPEG-7 silhouettes (largest object, external contour)\n"
            << "| contour | mean | median | max |\n|---|---|---|---|\n"
            << table_row("raw chain, m = 3", error_m3) << "\n"
            << table_row("raw chain, m = 4", error_m4) << "\n"
            << table_row("smoothed (sigma 1), m = 3", error_m3_smoothed) << "\n"
            << table_row("smoothed (sigma 1), m = 4", error_m4_smoothed) << "\n"
            << "largest point shift by smoothing: " << largest_shift_px << " px (bound " << shift_bound << " px)\n";
  for (const auto* errors : {&error_m3, &error_m4, &error_m3_smoothed, &error_m4_smoothed}) {
    CHECK(*std::max_element(errors->begin(), errors->end()) <= 1e-12);
  }
  // The thesis's claim (after Inesta): close to the full length for most objects.
  std::vector<double> magnitude_m3(error_m3.size());
  std::transform(error_m3.begin(), error_m3.end(), magnitude_m3.begin(), [](double e) { return std::abs(e); });
  CHECK(summarise(magnitude_m3).median < 0.10);
}
