#include "agarre/grasp/grasp_evaluation.hpp"

#include <cmath>
#include <numbers>
#include <stdexcept>
#include <string>

namespace agarre::grasp {

namespace {

constexpr double rad_to_deg = 180.0 / std::numbers::pi;

double signed_angle_deg(cv::Point2d from, cv::Point2d to) {
  return std::atan2(from.x * to.y - from.y * to.x, from.dot(to)) * rad_to_deg;
}

void require(bool condition, const std::string& message) {
  if (!condition) throw std::invalid_argument(message);
}

}  // namespace

std::string_view to_string(GraspType type) {
  return type == GraspType::squeezing ? "squeezing" : "expansion";
}

QualityValues quality_values(double alpha1_deg, double alpha2_deg, double beta1_deg, double beta2_deg,
                             double gamma_px, const CriteriaThresholds& thresholds, const QualityWeights& weights) {
  QualityValues q;
  q.q_alpha = ((180.0 - alpha1_deg) + (180.0 - alpha2_deg)) / (2.0 * (180.0 - thresholds.alpha_deg));
  q.q_beta = (std::abs(beta1_deg) + std::abs(beta2_deg)) / (2.0 * thresholds.beta_deg);
  q.q_gamma = gamma_px / thresholds.gamma_px;
  q.quality = weights.alpha * q.q_alpha + weights.beta * q.q_beta + weights.gamma * q.q_gamma;
  return q;
}

std::optional<GraspEvaluation> evaluate_contacts(cv::Point2d p1, const PointGeometry& g1, cv::Point2d p2,
                                                 const PointGeometry& g2, cv::Point2d centroid,
                                                 const EvaluationParams& params) {
  const cv::Point2d line = p2 - p1;
  const double opening = std::hypot(line.x, line.y);
  if (!g1.valid || !g2.valid || opening < 1e-9) return std::nullopt;
  const cv::Point2d u = line / opening;  // grasp line, from contact 1 to contact 2
  GraspEvaluation e;
  // Squeezing when the inward normals point along the line towards each other, expansion when
  // they point away from each other (a mixed pair gets large β's and fails).
  e.type = g1.inward_normal.dot(u) - g2.inward_normal.dot(u) >= 0.0 ? GraspType::squeezing : GraspType::expansion;
  // Finger 1 pushes along +u when squeezing and along -u when expanding; finger 2 the opposite.
  const cv::Point2d force1 = e.type == GraspType::squeezing ? u : -u;
  e.alpha1_deg = g1.angle_deg;
  e.alpha2_deg = g2.angle_deg;
  e.beta1_deg = signed_angle_deg(g1.inward_normal, force1);
  e.beta2_deg = signed_angle_deg(g2.inward_normal, -force1);
  // From the midpoint, so that swapping the contacts gives bit-identical values (the brute
  // force and the search see the same pair in either order).
  const cv::Point2d to_centroid = centroid - 0.5 * (p1 + p2);
  e.gamma_px = std::abs(u.x * to_centroid.y - u.y * to_centroid.x);
  e.opening_px = opening;
  const CriteriaThresholds& t = params.thresholds;
  const QualityValues q = quality_values(e.alpha1_deg, e.alpha2_deg, e.beta1_deg, e.beta2_deg, e.gamma_px, t,
                                         params.weights);
  e.q_alpha = q.q_alpha;
  e.q_beta = q.q_beta;
  e.q_gamma = q.q_gamma;
  e.quality = q.quality;
  e.failing = (e.alpha1_deg < t.alpha_deg) + (e.alpha2_deg < t.alpha_deg) + (std::abs(e.beta1_deg) > t.beta_deg) +
              (std::abs(e.beta2_deg) > t.beta_deg) + (e.gamma_px > t.gamma_px);
  e.feasible = opening >= params.gripper.min_opening_px && opening <= params.gripper.max_opening_px;
  return e;
}

std::optional<GraspEvaluation> evaluate_grasp(const vision::ObjectDescription& object, vision::LocationCoord first,
                                              vision::LocationCoord second, const EvaluationParams& params) {
  const int k = effective_k(params);
  const auto geometry_of = [&](vision::LocationCoord at) -> std::optional<PointGeometry> {
    if (at.contour < 0 || at.contour >= static_cast<int>(object.contours.size())) return std::nullopt;
    const vision::Contour& contour = object.contours[at.contour];
    if (at.point < 0 || at.point >= contour.point_count() || contour.point_count() < min_points_for_k(k))
      return std::nullopt;
    return point_geometry(contour, at.point, k, params.measure);
  };
  const auto g1 = geometry_of(first);
  const auto g2 = geometry_of(second);
  if (!g1 || !g2 || !(object.moments.area_px2 > 0.0)) return std::nullopt;
  return evaluate_contacts(object.contours[first.contour].points[first.point], *g1,
                           object.contours[second.contour].points[second.point], *g2, object.moments.centroid,
                           params);
}

int effective_k(const EvaluationParams& params) {
  return params.k > 0 ? params.k : k_from_finger_width(params.gripper.finger_width_px);
}

void validate(const EvaluationParams& params) {
  validate(params.gripper);
  const CriteriaThresholds& t = params.thresholds;
  require(std::isfinite(t.alpha_deg) && t.alpha_deg > 0.0 && t.alpha_deg < 180.0,
          "thresholds.alpha_deg must be in (0, 180) degrees (180 is a straight contour)");
  require(std::isfinite(t.beta_deg) && t.beta_deg > 0.0 && t.beta_deg < 45.0,
          "thresholds.beta_deg must be in (0, 45) degrees");
  require(std::isfinite(t.gamma_px) && t.gamma_px > 0.0, "thresholds.gamma_px must be positive, in pixels");
  const QualityWeights& w = params.weights;
  require(std::isfinite(w.alpha) && std::isfinite(w.beta) && std::isfinite(w.gamma) && w.alpha >= 0.0 &&
              w.beta >= 0.0 && w.gamma >= 0.0 && w.alpha + w.beta + w.gamma > 0.0,
          "weights.alpha, weights.beta, weights.gamma must be >= 0 and not all 0");
  require(params.k >= 0 && params.k <= 1000, "k must be in [0, 1000] contour points (0: from the finger width)");
}

bool better(const GraspEvaluation& a, const GraspEvaluation& b) {
  if (a.feasible != b.feasible) return a.feasible;
  if (a.failing != b.failing) return a.failing < b.failing;
  return a.quality < b.quality;
}

}  // namespace agarre::grasp
