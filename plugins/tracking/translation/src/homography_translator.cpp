#include "agarre/tracking/homography_translator.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>
#include <stdexcept>
#include <string>

#include <opencv2/calib3d.hpp>

#include "agarre/tracking/curvature_matching.hpp"
#include "agarre/tracking/translation_steps.hpp"

namespace agarre::tracking {

namespace {

void require(bool condition, const std::string& message) {
  if (!condition) throw std::invalid_argument(message);
}

bool fraction(double x) { return x > 0.0 && x < 0.5; }

int samples_of(double fraction_of_contour, int samples) {
  return std::max(1, static_cast<int>(std::lround(fraction_of_contour * samples)));
}

// Three corners closer to a line than this fraction of the object's size make the homography
// of four matches degenerate (three of the plate's corners lie on one edge).
constexpr double general_position_fraction = 0.05;

double distance_to_line(cv::Point2d p, cv::Point2d a, cv::Point2d b) {
  const cv::Point2d d = b - a;
  const double length = cv::norm(d);
  return length > 0.0 ? std::abs(d.x * (p.y - a.y) - d.y * (p.x - a.x)) / length : cv::norm(p - a);
}

// Peaks, highest first, taken in order as long as the first four have no three (nearly)
// collinear; the later ones (for RANSAC) are taken as they come.
std::vector<double> corners_in_general_position(const std::vector<double>& peaks,
                                                const std::vector<cv::Point2d>& samples, int count,
                                                double min_distance_px) {
  std::vector<double> chosen;
  std::vector<cv::Point2d> points;
  for (double peak : peaks) {
    if (static_cast<int>(chosen.size()) == count) break;
    const cv::Point2d p = point_at(samples, peak);
    bool collinear = false;
    if (chosen.size() < 4)
      for (std::size_t i = 0; i < points.size() && !collinear; ++i)
        for (std::size_t j = i + 1; j < points.size() && !collinear; ++j)
          collinear = distance_to_line(p, points[i], points[j]) < min_distance_px;
    if (collinear) continue;
    chosen.push_back(peak);
    points.push_back(p);
  }
  return chosen;
}

}  // namespace

void validate(const HomographyTranslationParams& p) {
  require(p.corner_count >= 4, "corner_count must be at least 4 (a homography needs four matches), got " +
                                   std::to_string(p.corner_count));
  require(p.samples >= 32 && p.samples <= 4096, "samples must be in [32, 4096], got " + std::to_string(p.samples));
  require(fraction(p.curvature_k_fraction), "curvature_k_fraction must be in (0, 0.5)");
  require(fraction(p.suppression_fraction), "suppression_fraction must be in (0, 0.5)");
  require(fraction(p.neighbourhood_fraction), "neighbourhood_fraction must be in (0, 0.5)");
  require(fraction(p.search_fraction), "search_fraction must be in (0, 0.5)");
  require(p.min_corner_turn_deg >= 0.0 && p.min_corner_turn_deg < 180.0, "min_corner_turn_deg must be in [0, 180)");
  require(p.ransac_threshold_px > 0.0, "ransac_threshold_px must be positive");
  require(p.alignment_tie_ratio >= 1.0, "alignment_tie_ratio must be at least 1");
  require(p.corner_count * 2 * samples_of(p.suppression_fraction, p.samples) < p.samples,
          "corner_count corners cannot be suppression_fraction of the contour apart");
}

HomographyTranslator::HomographyTranslator(HomographyTranslationParams params) : params_(params) { validate(params_); }

TranslationResult HomographyTranslator::translate(const grasp::GraspDescription& grasp,
                                                  const vision::ObjectDescription& object) {
  TranslationResult result;
  if (!usable_object(object, result)) return result;
  const int n = params_.samples;
  const int k = samples_of(params_.curvature_k_fraction, n);
  const auto& from_contour = grasp.object().external().points;
  const auto& to_contour = object.external().points;
  if (static_cast<int>(from_contour.size()) < 3 || static_cast<int>(to_contour.size()) < 3) {
    result.status = TranslationStatus::too_few_corners;
    result.reason = "an external contour has fewer than three points";
    return result;
  }
  resample_closed(from_contour, n, from_samples_);
  resample_closed(to_contour, n, to_samples_);
  turning_function(from_samples_, k, scratch_, from_turn_);
  turning_function(to_samples_, k, scratch_, to_turn_);

  const std::vector<double> peaks = cyclic_peaks(from_turn_, 3 * params_.corner_count,
                                                 samples_of(params_.suppression_fraction, n),
                                                 params_.min_corner_turn_deg);
  const std::vector<double> corners = corners_in_general_position(
      peaks, from_samples_, params_.corner_count, general_position_fraction * std::sqrt(grasp.object().moments.area_px2));
  if (static_cast<int>(corners.size()) < 4) {
    std::ostringstream why;
    why << "the old contour has " << corners.size() << " curvature peaks turning at least min_corner_turn_deg "
        << params_.min_corner_turn_deg << " deg with no three on a line, and a homography needs four";
    result.status = TranslationStatus::too_few_corners;
    result.reason = why.str();
    return result;
  }

  // Global alignment of the two turning functions (both contours run clockwise, so a cyclic
  // shift suffices); among symmetric alternatives the one that moves the corners least.
  const std::vector<int> shifts = cyclic_alignments(from_turn_, to_turn_, params_.alignment_tie_ratio);
  int shift = shifts.front();
  double least_motion = std::numeric_limits<double>::infinity();
  for (int s : shifts) {
    double motion = 0.0;
    for (double c : corners) motion += cv::norm(point_at(to_samples_, c + s) - point_at(from_samples_, c));
    if (motion < least_motion) {
      least_motion = motion;
      shift = s;
    }
  }

  from_points_.clear();
  to_points_.clear();
  const int range = samples_of(params_.search_fraction, n);
  const int half_width = samples_of(params_.neighbourhood_fraction, n);
  for (double c : corners) {
    const double matched = match_neighbourhood(from_turn_, c, to_turn_, c + shift, range, half_width);
    const cv::Point2d a = point_at(from_samples_, c), b = point_at(to_samples_, matched);
    from_points_.emplace_back(a);
    to_points_.emplace_back(b);
    result.correspondences.emplace_back(a, b);
  }
  const int method = static_cast<int>(from_points_.size()) > 4 ? cv::RANSAC : 0;
  const cv::Mat h = cv::findHomography(from_points_, to_points_, method, params_.ransac_threshold_px);
  if (h.empty() || !cv::checkRange(h)) {
    result.status = TranslationStatus::homography_failed;
    result.reason = "the curvature matches give no homography (three or more matched corners are collinear)";
    return result;
  }
  homography_ = cv::Matx33d(h);
  const auto map = [&](cv::Point2d p) {
    const cv::Vec3d q = homography_ * cv::Vec3d(p.x, p.y, 1.0);
    return cv::Point2d(q[0] / q[2], q[1] / q[2]);
  };
  result.mapped1 = map(grasp.point1());
  result.mapped2 = map(grasp.point2());
  if (!std::isfinite(result.mapped1.x + result.mapped1.y + result.mapped2.x + result.mapped2.y)) {
    result.status = TranslationStatus::homography_failed;
    result.reason = "the homography sends a grasp point to infinity";
    return result;
  }
  finish_translation(grasp, object, result);
  return result;
}

}  // namespace agarre::tracking
