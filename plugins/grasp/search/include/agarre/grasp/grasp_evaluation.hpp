// Grasp evaluation (thesis §5.2.6 and §5.2.7 step 4, table 5.2): the stability criteria of a
// pair of contact points, their normalised quality values and the global value, 0 optimal.
#pragma once

#include <optional>

#include <opencv2/core/types.hpp>

#include "agarre/grasp/curvature.hpp"
#include "agarre/grasp/grasp_type.hpp"
#include "agarre/grasp/gripper.hpp"
#include "agarre/vision/object_description.hpp"

namespace agarre::grasp {

struct CriteriaThresholds {
  double alpha_deg = 160.0;  // α: the contour angle at a contact must be at least this
  double beta_deg = 10.0;    // β: largest angle between a contact normal and the grasp line
  double gamma_px = 25.0;    // γ: largest distance from the grasp line to the centroid
};

// Weights of the three normalised quality values in the global value (equal in the thesis).
struct QualityWeights {
  double alpha = 1.0;
  double beta = 1.0;
  double gamma = 1.0;
};

struct EvaluationParams {
  GripperModel gripper;
  CriteriaThresholds thresholds;
  QualityWeights weights;
  CurvatureMeasure measure = CurvatureMeasure::k_torsion;
  int k = 0;  // k of the curvature, in contour points; 0: from gripper.finger_width_px
};

// The measurements of table 5.2 and what follows from them.
struct GraspEvaluation {
  GraspType type = GraspType::squeezing;
  double alpha1_deg = 0.0;  // α1, α2: contour angle at each contact (180 = flat)
  double alpha2_deg = 0.0;
  // β1, β2: signed angle from each contact's inward normal to the direction of the force that
  // finger must apply along the grasp line, positive clockwise on the screen, in (-180, 180].
  double beta1_deg = 0.0;
  double beta2_deg = 0.0;
  double gamma_px = 0.0;    // γ1,2: distance from the grasp line to the silhouette's centroid
  double opening_px = 0.0;  // distance between the contacts
  // Normalised values, 0 optimal, 1 at the threshold (see quality_values()).
  double q_alpha = 0.0;
  double q_beta = 0.0;
  double q_gamma = 0.0;
  double quality = 0.0;  // global value: weighted sum, >= 0, 0 optimal
  int failing = 0;       // how many of the five tests α1, α2, β1, β2, γ fail
  bool feasible = false; // the opening is within the gripper's range
};

struct QualityValues {
  double q_alpha = 0.0;
  double q_beta = 0.0;
  double q_gamma = 0.0;
  double quality = 0.0;
};

// Normalisation by the thresholds: q_α = mean_i (180 - α_i) / (180 - α), q_β = mean_i |β_i| / β,
// q_γ = γ / γ_thr; quality = w_α q_α + w_β q_β + w_γ q_γ.
QualityValues quality_values(double alpha1_deg, double alpha2_deg, double beta1_deg, double beta2_deg,
                             double gamma_px, const CriteriaThresholds& thresholds, const QualityWeights& weights);

// From the geometry of two contacts; nullopt when the points coincide or a normal is undefined.
std::optional<GraspEvaluation> evaluate_contacts(cv::Point2d p1, const PointGeometry& g1, cv::Point2d p2,
                                                 const PointGeometry& g2, cv::Point2d centroid,
                                                 const EvaluationParams& params);

// The evaluation procedure on its own (thesis §5.2: the tracking filter uses it to check a
// tracked grasp): an object and two points given by their location coordinates. nullopt when a
// point is not on the object, its contour is too short for k, or the contacts are degenerate.
std::optional<GraspEvaluation> evaluate_grasp(const vision::ObjectDescription& object, vision::LocationCoord first,
                                              vision::LocationCoord second, const EvaluationParams& params);

// Effective k (params.k, or from the finger width). Throws std::invalid_argument naming the
// parameter when the parameters are out of range.
int effective_k(const EvaluationParams& params);
void validate(const EvaluationParams& params);

// Ordering of candidates: feasible first, then fewer failing tests, then lower quality.
bool better(const GraspEvaluation& a, const GraspEvaluation& b);

}  // namespace agarre::grasp
