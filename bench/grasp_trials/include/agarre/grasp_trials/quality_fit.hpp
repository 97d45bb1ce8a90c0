// The learned quality's fit and its evaluation (issue 24, thesis §7.3): logistic regression of
// "held" on the measures of the thesis's evaluation (agarre/grasp/learned_quality.hpp), by
// Newton's method (IRLS) with an L2 penalty, on the trials of some classes; then, on the objects of
// the other classes, the grasp the search chooses with the hand-set weights against the one the
// model chooses among the same candidates, each judged by its trials.
#pragma once

#include <Eigen/Core>
#include <filesystem>
#include <map>
#include <set>
#include <string>
#include <vector>

#include "agarre/grasp/learned_quality.hpp"

namespace agarre::grasp_trials {

// One row of agarre-grasp-trials' CSV, the fields the fit uses.
struct TrialRow {
  std::string image, cls;
  int rank = 0;  // among the object's outside candidates, 0 = the search's choice
  grasp::GraspEvaluation evaluation;  // measures, normalised values, failing (feasible: true)
  grasp::QualityContext context;
  bool held = false;
};

// Throws std::runtime_error naming the file and line of a row it cannot read.
std::vector<TrialRow> read_trials_csv(const std::filesystem::path& file);

struct LogisticFit {
  Eigen::VectorXd beta;  // [intercept, w_1 .. w_d] on standardised features
  int iterations = 0;
  bool converged = false;
};

// Minimises -log-likelihood + l2/2 * |w|^2 (the intercept is not penalised) by Newton's method.
// X: n x d, already standardised; y: n labels 0/1.
LogisticFit fit_logistic(const Eigen::MatrixXd& x, const Eigen::VectorXd& y, double l2, int max_iterations = 100);

// Standardises the rows' features (mean and standard deviation over `rows`, scale 1 for a
// constant feature), fits, and returns the model in the data file's terms.
grasp::LearnedQuality fit_quality(const std::vector<TrialRow>& rows, const std::vector<grasp::QualityFeature>& features,
                                  double l2, LogisticFit* fit = nullptr);

// The grasp each method chooses on one object and how its trials went.
struct ObjectChoice {
  std::string image, cls;
  int candidates = 0;        // candidates tried
  int hand_rank = 0;         // the lowest rank tried (the search's own choice when rank 0 was tried)
  int learned_rank = 0;      // the candidate of highest logit (ties: the lower rank)
  int hand_held = 0, hand_trials = 0;
  int learned_held = 0, learned_trials = 0;
  int best_held = 0, best_trials = 0;  // the candidate held most often (an upper bound for any ranking)
};

std::vector<ObjectChoice> compare_choices(const std::vector<TrialRow>& rows, const grasp::LearnedQuality& model);

// The same choices judged by other trials of the chosen candidates (an evaluation run of
// agarre-grasp-trials --plan with another seed): each choice's held and trial counts become those
// of `rows` for its image and rank; best_* are left as they were.
void rejudge(std::vector<ObjectChoice>& choices, const std::vector<TrialRow>& rows);

// Classes listed in `test` go to the test split, the others to training.
void split_by_class(const std::vector<TrialRow>& rows, const std::set<std::string>& test, std::vector<TrialRow>& train_rows,
                    std::vector<TrialRow>& test_rows);

}  // namespace agarre::grasp_trials
