// A grasp quality learned from physical trials (thesis §7.3, future work: "a learning mechanism
// could be studied to use experience from previously executed grasps"): a logistic model of the
// probability that a candidate is held, over the measures of the thesis's evaluation (§5.2.6),
// read from a data file (docs/grasp-search.md, "Learned quality"). It replaces the hand-set
// weighted sum only in the ranking of the candidates (step 5).
#pragma once

#include <filesystem>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "agarre/grasp/grasp_evaluation.hpp"

namespace agarre::grasp {

// The measures a model may use. Each is computed from a candidate's evaluation and the scene it
// was found in, and none depends on the image's scale except through the thresholds.
enum class QualityFeature {
  q_alpha,            // normalised curvature value (grasp_evaluation.hpp), 0 flat, 1 at α
  q_beta,             // normalised force-closure value, 0 along the normals, 1 at β
  q_gamma,            // normalised distance from the grasp line to the centroid, 1 at γ
  failing,            // how many of the five tests fail
  opening_rel,        // opening over the gripper's largest opening
  size_rel,           // the object's size (square root of its area) over the largest opening
  opening_over_size,  // opening over the object's size
};

std::string_view to_string(QualityFeature feature);
std::optional<QualityFeature> quality_feature_from(std::string_view name);
const std::vector<std::string>& quality_feature_names();

// What a feature needs besides the evaluation.
struct QualityContext {
  double object_size_px = 0.0;   // sqrt(area) of the silhouette
  double max_opening_px = 0.0;   // the gripper's largest opening on the image
};

double feature_value(QualityFeature feature, const GraspEvaluation& evaluation, const QualityContext& context);

struct QualityTerm {
  QualityFeature feature = QualityFeature::q_alpha;
  double mean = 0.0;    // the feature is standardised: (value - mean) / scale
  double scale = 1.0;   // > 0
  double weight = 0.0;  // coefficient of the standardised value in the logit
};

// logit = intercept + sum_i weight_i (x_i - mean_i) / scale_i; P(held) = 1 / (1 + e^-logit).
struct LearnedQuality {
  double intercept = 0.0;
  std::vector<QualityTerm> terms;
  std::string source;  // the file it was read from (for messages)

  double logit(const GraspEvaluation& evaluation, const QualityContext& context) const;
  double probability(const GraspEvaluation& evaluation, const QualityContext& context) const;
};

// Ordering of candidates under a learned model: feasible first, then the higher logit, then
// better() (so that equal scores keep the hand-set order).
bool learned_better(const GraspEvaluation& a, const GraspEvaluation& b, const LearnedQuality& model,
                    const QualityContext& context);

struct QualityModelLoad {
  std::optional<LearnedQuality> model;  // set iff errors is empty
  std::vector<std::string> errors;      // "file:line: sentence", every problem of the file
};

// The data file (docs/grasp-search.md, "Learned quality"):
//   <quality_model version="1">
//     <intercept value="0.4"/>
//     <term feature="q_beta" mean="0.3" scale="0.2" weight="-0.8"/>   one or more, distinct features
//     <split train="Bone apple ..." test="Glas ..."/>                  optional, what it was fitted on
//     <fit trials="1680" l2="1.0" .../>                                optional, free attributes
//   </quality_model>
QualityModelLoad load_quality_model(const std::filesystem::path& file);
QualityModelLoad parse_quality_model(std::string_view xml, const std::string& file_name);

// The file's text for `model`; `split_train`, `split_test` (class names separated by spaces) and
// `fit_attributes` (name, value) are written when not empty. Reads back with load_quality_model.
std::string quality_model_xml(const LearnedQuality& model, const std::string& comment, const std::string& split_train,
                              const std::string& split_test,
                              const std::vector<std::pair<std::string, std::string>>& fit_attributes);

}  // namespace agarre::grasp
