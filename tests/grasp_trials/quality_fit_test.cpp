// The learned quality's fit (bench/grasp_trials, thesis §7.3): logistic regression by Newton's
// method recovers the weights that generated labelled data, in the data file's terms too; the L2
// penalty shrinks them; and the comparison of choices on an object picks, for each ranking, the
// candidate it should and counts that candidate's trials.
#include <catch2/catch.hpp>

#include <cmath>
#include <cstdint>
#include <random>

#include "agarre/grasp_trials/quality_fit.hpp"

namespace {
using namespace agarre;
using namespace agarre::grasp_trials;

// A fixed stream of normal and uniform draws (Box-Muller on the engine's raw bits, the same on
// every standard library).
struct Draws {
  std::mt19937_64 engine{20261222};
  double uniform() { return static_cast<double>(engine() >> 11) * 0x1.0p-53; }
  double normal() {
    const double u = std::max(uniform(), 1e-300), v = uniform();
    return std::sqrt(-2.0 * std::log(u)) * std::cos(2.0 * 3.14159265358979323846 * v);
  }
};

double sigmoid(double z) { return 1.0 / (1.0 + std::exp(-z)); }

}  // namespace

TEST_CASE("Newton's method recovers the weights that generated the labels", "[fit]") {
  Draws draws;
  const Eigen::Vector4d truth(0.3, -1.2, 0.8, 0.0);  // intercept, then three features (the last unused)
  const int n = 20000;
  Eigen::MatrixXd x(n, 3);
  Eigen::VectorXd y(n);
  for (int i = 0; i < n; ++i) {
    for (int j = 0; j < 3; ++j) x(i, j) = draws.normal();
    const double z = truth(0) + x.row(i).dot(truth.tail<3>());
    y(i) = draws.uniform() < sigmoid(z) ? 1.0 : 0.0;
  }
  const LogisticFit fit = fit_logistic(x, y, 1e-6);
  CHECK(fit.converged);
  CHECK(fit.iterations < 20);
  INFO("fitted " << fit.beta.transpose());
  // The standard error of each weight is about 2 / sqrt(n) = 0.014 here: 0.06 is four of them.
  for (int k = 0; k < 4; ++k) CHECK(fit.beta(k) == Approx(truth(k)).margin(0.06));

  // A strong penalty shrinks the weights (not the intercept's role of matching the base rate).
  const LogisticFit shrunk = fit_logistic(x, y, 1e4);
  CHECK(shrunk.beta.tail<3>().norm() < 0.5 * fit.beta.tail<3>().norm());
}

TEST_CASE("the fitted model, in the data file's terms, gives the generating logit on any candidate", "[fit]") {
  Draws draws;
  // Raw units: held when the force-closure value is low and fewer tests fail.
  const auto true_logit = [](const grasp::GraspEvaluation& e) { return 2.0 - 3.0 * e.q_beta - 1.0 * e.failing; };
  std::vector<TrialRow> rows;
  for (int i = 0; i < 20000; ++i) {
    TrialRow r;
    r.evaluation.q_beta = 0.2 + 0.5 * draws.uniform() * 2.0;
    r.evaluation.failing = static_cast<int>(draws.uniform() * 3.0);
    r.evaluation.q_gamma = draws.uniform();  // unrelated to the outcome
    r.context = {400.0, 280.0};
    r.held = draws.uniform() < sigmoid(true_logit(r.evaluation));
    rows.push_back(r);
  }
  LogisticFit fit;
  const grasp::LearnedQuality model =
      fit_quality(rows, {grasp::QualityFeature::q_beta, grasp::QualityFeature::failing, grasp::QualityFeature::q_gamma}, 1e-6, &fit);
  REQUIRE(fit.converged);
  REQUIRE(model.terms.size() == 3);
  // Raw coefficients: weight / scale.
  CHECK(model.terms[0].weight / model.terms[0].scale == Approx(-3.0).margin(0.25));
  CHECK(model.terms[1].weight / model.terms[1].scale == Approx(-1.0).margin(0.12));
  CHECK(model.terms[2].weight / model.terms[2].scale == Approx(0.0).margin(0.2));
  grasp::GraspEvaluation probe;
  probe.q_beta = 0.5;
  probe.failing = 1;
  probe.q_gamma = 0.5;
  CHECK(model.logit(probe, {400.0, 280.0}) == Approx(true_logit(probe)).margin(0.1));
}

TEST_CASE("each ranking's choice on an object is judged by that candidate's trials", "[fit]") {
  const auto row = [](const std::string& image, int rank, double q_beta, bool held) {
    TrialRow r;
    r.image = image;
    r.cls = "shape";
    r.rank = rank;
    r.evaluation.q_beta = q_beta;
    r.context = {100.0, 200.0};
    r.held = held;
    return r;
  };
  // Rank 0 (the hand-set choice) has a high force-closure value and is held once in three;
  // rank 5 has the lowest and is held three times; rank 2 in between, held twice.
  const std::vector<TrialRow> rows = {row("a.png", 0, 0.9, true),  row("a.png", 0, 0.9, false), row("a.png", 0, 0.9, false),
                                      row("a.png", 2, 0.5, true),  row("a.png", 2, 0.5, true),  row("a.png", 2, 0.5, false),
                                      row("a.png", 5, 0.1, true),  row("a.png", 5, 0.1, true),  row("a.png", 5, 0.1, true),
                                      row("b.png", 1, 0.2, false), row("b.png", 3, 0.2, true)};
  grasp::LearnedQuality low_beta;
  low_beta.terms = {{grasp::QualityFeature::q_beta, 0.0, 1.0, -1.0}};
  const std::vector<ObjectChoice> choices = compare_choices(rows, low_beta);
  REQUIRE(choices.size() == 2);
  const ObjectChoice& a = choices[0];
  CHECK(a.image == "a.png");
  CHECK(a.candidates == 3);
  CHECK(a.hand_rank == 0);
  CHECK(a.learned_rank == 5);
  CHECK((a.hand_held == 1 && a.hand_trials == 3));
  CHECK((a.learned_held == 3 && a.learned_trials == 3));
  CHECK((a.best_held == 3 && a.best_trials == 3));
  // Equal logits: the lower rank, the hand-set one.
  const ObjectChoice& b = choices[1];
  CHECK(b.hand_rank == 1);
  CHECK(b.learned_rank == 1);
  CHECK(b.learned_held == 0);
  CHECK(b.best_held == 1);

  std::vector<TrialRow> train, test;
  split_by_class(rows, {"shape"}, train, test);
  CHECK(train.empty());
  CHECK(test.size() == rows.size());
}
