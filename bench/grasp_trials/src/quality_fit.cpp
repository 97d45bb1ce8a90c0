#include "agarre/grasp_trials/quality_fit.hpp"

#include <Eigen/Cholesky>
#include <algorithm>
#include <cmath>
#include <fstream>
#include <stdexcept>
#include <tuple>

namespace agarre::grasp_trials {

namespace {

std::vector<std::string> split_csv_line(const std::string& line) {
  std::vector<std::string> out(1);
  bool quoted = false;
  for (std::size_t i = 0; i < line.size(); ++i) {
    const char c = line[i];
    if (quoted) {
      if (c == '"' && i + 1 < line.size() && line[i + 1] == '"') {
        out.back() += '"';
        ++i;
      } else if (c == '"') {
        quoted = false;
      } else {
        out.back() += c;
      }
    } else if (c == '"') {
      quoted = true;
    } else if (c == ',') {
      out.emplace_back();
    } else if (c != '\r') {
      out.back() += c;
    }
  }
  return out;
}

}  // namespace

std::vector<TrialRow> read_trials_csv(const std::filesystem::path& file) {
  std::ifstream in(file);
  if (!in) throw std::runtime_error(file.string() + ": cannot open the trials file");
  std::string line;
  if (!std::getline(in, line)) throw std::runtime_error(file.string() + ":1: no header");
  const std::vector<std::string> header = split_csv_line(line);
  const auto column = [&](const std::string& name) {
    const auto it = std::find(header.begin(), header.end(), name);
    if (it == header.end()) throw std::runtime_error(file.string() + ":1: no column " + name);
    return static_cast<std::size_t>(it - header.begin());
  };
  const std::size_t c_image = column("image"), c_class = column("class"), c_rank = column("rank"),
                    c_size = column("object_size_px"), c_max = column("max_opening_px"), c_a1 = column("alpha1_deg"),
                    c_a2 = column("alpha2_deg"), c_b1 = column("beta1_deg"), c_b2 = column("beta2_deg"),
                    c_g = column("gamma_px"), c_open = column("opening_px"), c_fail = column("failing"),
                    c_qa = column("q_alpha"), c_qb = column("q_beta"), c_qg = column("q_gamma"),
                    c_q = column("quality"), c_held = column("held");
  std::vector<TrialRow> rows;
  for (int number = 2; std::getline(in, line); ++number) {
    if (line.empty()) continue;
    const std::vector<std::string> f = split_csv_line(line);
    if (f.size() != header.size())
      throw std::runtime_error(file.string() + ":" + std::to_string(number) + ": " + std::to_string(f.size()) +
                               " fields, the header has " + std::to_string(header.size()));
    try {
      TrialRow r;
      r.image = f[c_image];
      r.cls = f[c_class];
      r.rank = std::stoi(f[c_rank]);
      r.context.object_size_px = std::stod(f[c_size]);
      r.context.max_opening_px = std::stod(f[c_max]);
      grasp::GraspEvaluation& e = r.evaluation;
      e.alpha1_deg = std::stod(f[c_a1]);
      e.alpha2_deg = std::stod(f[c_a2]);
      e.beta1_deg = std::stod(f[c_b1]);
      e.beta2_deg = std::stod(f[c_b2]);
      e.gamma_px = std::stod(f[c_g]);
      e.opening_px = std::stod(f[c_open]);
      e.failing = std::stoi(f[c_fail]);
      e.q_alpha = std::stod(f[c_qa]);
      e.q_beta = std::stod(f[c_qb]);
      e.q_gamma = std::stod(f[c_qg]);
      e.quality = std::stod(f[c_q]);
      e.feasible = true;
      r.held = std::stoi(f[c_held]) != 0;
      rows.push_back(std::move(r));
    } catch (const std::logic_error&) {
      throw std::runtime_error(file.string() + ":" + std::to_string(number) + ": a field is not a number");
    }
  }
  return rows;
}

LogisticFit fit_logistic(const Eigen::MatrixXd& x, const Eigen::VectorXd& y, double l2, int max_iterations) {
  const Eigen::Index n = x.rows(), d = x.cols();
  Eigen::MatrixXd x1(n, d + 1);
  x1.col(0).setOnes();
  x1.rightCols(d) = x;
  LogisticFit fit;
  fit.beta = Eigen::VectorXd::Zero(d + 1);
  Eigen::VectorXd penalty = Eigen::VectorXd::Constant(d + 1, l2);
  penalty(0) = 0.0;
  for (fit.iterations = 1; fit.iterations <= max_iterations; ++fit.iterations) {
    const Eigen::VectorXd z = x1 * fit.beta;
    const Eigen::VectorXd p = z.unaryExpr([](double v) { return 1.0 / (1.0 + std::exp(-v)); });
    const Eigen::VectorXd w = (p.array() * (1.0 - p.array())).max(1e-12).matrix();
    const Eigen::VectorXd gradient = x1.transpose() * (y - p) - penalty.cwiseProduct(fit.beta);
    Eigen::MatrixXd hessian = x1.transpose() * w.asDiagonal() * x1;
    hessian.diagonal() += penalty;
    hessian.diagonal().array() += 1e-9;  // keeps a constant column (all labels equal) solvable
    const Eigen::VectorXd step = hessian.ldlt().solve(gradient);
    fit.beta += step;
    if (step.lpNorm<Eigen::Infinity>() < 1e-10) {
      fit.converged = true;
      break;
    }
  }
  return fit;
}

grasp::LearnedQuality fit_quality(const std::vector<TrialRow>& rows, const std::vector<grasp::QualityFeature>& features,
                                  double l2, LogisticFit* fit_out) {
  const Eigen::Index n = static_cast<Eigen::Index>(rows.size()), d = static_cast<Eigen::Index>(features.size());
  Eigen::MatrixXd x(n, d);
  Eigen::VectorXd y(n);
  for (Eigen::Index i = 0; i < n; ++i) {
    const TrialRow& r = rows[static_cast<std::size_t>(i)];
    for (Eigen::Index j = 0; j < d; ++j)
      x(i, j) = grasp::feature_value(features[static_cast<std::size_t>(j)], r.evaluation, r.context);
    y(i) = r.held ? 1.0 : 0.0;
  }
  grasp::LearnedQuality model;
  for (Eigen::Index j = 0; j < d; ++j) {
    grasp::QualityTerm term;
    term.feature = features[static_cast<std::size_t>(j)];
    term.mean = n > 0 ? x.col(j).mean() : 0.0;
    const double variance = n > 1 ? (x.col(j).array() - term.mean).square().sum() / static_cast<double>(n - 1) : 0.0;
    term.scale = variance > 1e-24 ? std::sqrt(variance) : 1.0;
    x.col(j) = (x.col(j).array() - term.mean) / term.scale;
    model.terms.push_back(term);
  }
  const LogisticFit fit = fit_logistic(x, y, l2);
  model.intercept = fit.beta(0);
  for (Eigen::Index j = 0; j < d; ++j) model.terms[static_cast<std::size_t>(j)].weight = fit.beta(j + 1);
  if (fit_out) *fit_out = fit;
  return model;
}

std::vector<ObjectChoice> compare_choices(const std::vector<TrialRow>& rows, const grasp::LearnedQuality& model) {
  struct Candidate {
    const TrialRow* first = nullptr;
    int held = 0, trials = 0;
  };
  std::map<std::string, std::map<int, Candidate>> objects;  // image -> rank -> candidate
  for (const TrialRow& r : rows) {
    Candidate& c = objects[r.image][r.rank];
    if (!c.first) c.first = &r;
    c.held += r.held ? 1 : 0;
    ++c.trials;
  }
  std::vector<ObjectChoice> out;
  for (const auto& [image, candidates] : objects) {
    ObjectChoice choice;
    choice.image = image;
    choice.cls = candidates.begin()->second.first->cls;
    choice.candidates = static_cast<int>(candidates.size());
    const Candidate* hand = &candidates.begin()->second;  // the lowest rank
    choice.hand_rank = candidates.begin()->first;
    const Candidate* learned = hand;
    double best_logit = model.logit(hand->first->evaluation, hand->first->context);
    const Candidate* best = hand;
    for (const auto& [rank, c] : candidates) {
      const double z = model.logit(c.first->evaluation, c.first->context);
      if (z > best_logit) {
        best_logit = z;
        learned = &c;
        choice.learned_rank = rank;
      }
      if (c.held * best->trials > best->held * c.trials) best = &c;
    }
    if (learned == hand) choice.learned_rank = choice.hand_rank;
    choice.hand_held = hand->held;
    choice.hand_trials = hand->trials;
    choice.learned_held = learned->held;
    choice.learned_trials = learned->trials;
    choice.best_held = best->held;
    choice.best_trials = best->trials;
    out.push_back(choice);
  }
  return out;
}

void rejudge(std::vector<ObjectChoice>& choices, const std::vector<TrialRow>& rows) {
  std::map<std::pair<std::string, int>, std::pair<int, int>> counts;  // (image, rank) -> (held, trials)
  for (const TrialRow& r : rows) {
    auto& [held, trials] = counts[{r.image, r.rank}];
    held += r.held ? 1 : 0;
    ++trials;
  }
  const auto count = [&](const std::string& image, int rank) {
    const auto it = counts.find({image, rank});
    return it == counts.end() ? std::make_pair(0, 0) : it->second;
  };
  for (ObjectChoice& c : choices) {
    std::tie(c.hand_held, c.hand_trials) = count(c.image, c.hand_rank);
    std::tie(c.learned_held, c.learned_trials) = count(c.image, c.learned_rank);
  }
}

void split_by_class(const std::vector<TrialRow>& rows, const std::set<std::string>& test, std::vector<TrialRow>& train_rows,
                    std::vector<TrialRow>& test_rows) {
  for (const TrialRow& r : rows) (test.count(r.cls) ? test_rows : train_rows).push_back(r);
}

}  // namespace agarre::grasp_trials
