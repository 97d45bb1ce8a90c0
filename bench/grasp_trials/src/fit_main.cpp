// agarre-grasp-quality-fit: fits the learned grasp quality on the trials of the training classes
// and compares, on the objects of the test classes, the grasp the hand-set weights choose with
// the one the model chooses (docs/grasp-search.md, "Learned quality"). Writes the data file.
#include <CLI/CLI.hpp>

#include <fstream>
#include <iomanip>
#include <iostream>
#include <sstream>
#include <tuple>

#include "agarre/campaign/results.hpp"
#include "agarre/grasp_trials/quality_fit.hpp"

using namespace agarre;

namespace {

// Every third class of the 35 MPEG-7 classes in the order of `ls` (C locale), from the third:
// the test split of docs/grasp-search.md. The others train.
const std::vector<std::string> kDefaultTestClasses = {
    "Heart", "bird", "carriage", "classic", "device2", "device8", "flatfish", "hammer", "lizzard", "rat", "stef"};

std::string joined(const std::set<std::string>& names) {
  std::string out;
  for (const auto& n : names) out += (out.empty() ? "" : " ") + n;
  return out;
}

std::string rate(int k, int n) {
  const campaign::Interval ci = campaign::wilson(k, n);
  std::ostringstream s;
  s << std::fixed << std::setprecision(1) << k << "/" << n << " = " << (n ? 100.0 * k / n : 0.0) << " % [" << 100.0 * ci.low
    << ", " << 100.0 * ci.high << "]";
  return s.str();
}

std::vector<grasp_trials::TrialRow> read_all(const std::vector<std::string>& files) {
  std::vector<grasp_trials::TrialRow> rows;
  for (const auto& file : files) {
    auto more = grasp_trials::read_trials_csv(file);
    rows.insert(rows.end(), more.begin(), more.end());
  }
  return rows;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"Fit the learned grasp quality on trials and compare it with the hand-set weights on other classes"};
  std::vector<std::string> trials_files;
  std::string out_model;
  std::vector<std::string> test_classes = kDefaultTestClasses;
  std::vector<std::string> feature_names = {"q_alpha", "q_beta", "q_gamma", "failing", "opening_rel", "size_rel",
                                            "opening_over_size"};
  double l2 = 1.0;
  std::string plan_out;
  std::vector<std::string> evaluation_files;
  app.add_option("--trials", trials_files, "CSV files of agarre-grasp-trials")->required()->check(CLI::ExistingFile);
  app.add_option("--out", out_model, "The data file to write (e.g. plugins/grasp/data/learned_quality.xml)");
  app.add_option("--test-classes", test_classes, "Classes of the test split (default: the list of the docs)")->delimiter(',');
  app.add_option("--features", feature_names, "Measures of the model")->delimiter(',');
  app.add_option("--l2", l2, "L2 penalty on the standardised weights")->check(CLI::NonNegativeNumber);
  app.add_option("--plan-out", plan_out,
                 "Write the test objects' chosen candidates (image,rank) for an evaluation run of agarre-grasp-trials --plan");
  app.add_option("--evaluation", evaluation_files,
                 "CSV files of that evaluation run: the test split's rates are then judged by its trials")
      ->check(CLI::ExistingFile);
  CLI11_PARSE(app, argc, argv);

  std::vector<grasp::QualityFeature> features;
  for (const auto& name : feature_names) {
    const auto f = grasp::quality_feature_from(name);
    if (!f) {
      std::cerr << "--features: " << name << " is not a measure\n";
      return 2;
    }
    features.push_back(*f);
  }
  std::vector<grasp_trials::TrialRow> rows, evaluation_rows;
  try {
    rows = read_all(trials_files);
    evaluation_rows = read_all(evaluation_files);
  } catch (const std::exception& e) {
    std::cerr << e.what() << "\n";
    return 1;
  }
  const std::set<std::string> test(test_classes.begin(), test_classes.end());
  std::vector<grasp_trials::TrialRow> train_rows, test_rows;
  grasp_trials::split_by_class(rows, test, train_rows, test_rows);
  std::set<std::string> train_names, test_names;
  for (const auto& r : train_rows) train_names.insert(r.cls);
  for (const auto& r : test_rows) test_names.insert(r.cls);

  grasp_trials::LogisticFit fit;
  const grasp::LearnedQuality model = grasp_trials::fit_quality(train_rows, features, l2, &fit);
  int train_held = 0, test_held = 0;
  for (const auto& r : train_rows) train_held += r.held;
  for (const auto& r : test_rows) test_held += r.held;
  std::cout << "training: " << train_names.size() << " classes, " << train_rows.size() << " trials, " << train_held
            << " held\ntest: " << test_names.size() << " classes, " << test_rows.size() << " trials, " << test_held
            << " held\nfit: " << fit.iterations << " Newton iterations" << (fit.converged ? "" : " (not converged)")
            << ", l2 " << l2 << "\n  intercept " << model.intercept << "\n";
  for (const auto& t : model.terms)
    std::cout << "  " << std::left << std::setw(18) << grasp::to_string(t.feature) << std::right << " weight " << std::setw(10)
              << t.weight << "  (mean " << t.mean << ", scale " << t.scale << ")\n";

  const auto report = [&](const char* title, const std::vector<grasp_trials::TrialRow>& split,
                          const std::vector<grasp_trials::TrialRow>* rejudged_by) {
    auto choices = grasp_trials::compare_choices(split, model);
    if (rejudged_by) grasp_trials::rejudge(choices, *rejudged_by);
    int hk = 0, hn = 0, lk = 0, ln = 0, bk = 0, bn = 0, differ = 0;
    for (const auto& c : choices) {
      hk += c.hand_held, hn += c.hand_trials, lk += c.learned_held, ln += c.learned_trials;
      bk += c.best_held, bn += c.best_trials;
      differ += c.learned_rank != c.hand_rank;
    }
    std::cout << title << ": " << choices.size() << " objects, the model chooses another candidate on " << differ
              << "\n  hand-set weights (the search's choice): " << rate(hk, hn) << "\n  learned model:                          "
              << rate(lk, ln) << "\n";
    if (!rejudged_by) std::cout << "  best candidate tried (upper bound):     " << rate(bk, bn) << "\n";
    for (const auto& c : choices)
      if (c.learned_rank != c.hand_rank)
        std::cout << "    " << c.image << ": rank " << c.hand_rank << " held " << c.hand_held << "/" << c.hand_trials
                  << ", the model's rank " << c.learned_rank << " held " << c.learned_held << "/" << c.learned_trials << "\n";
    if (!plan_out.empty() && !rejudged_by && &split == &test_rows) {
      std::ofstream plan(plan_out);
      plan << "image,rank\n";
      for (const auto& c : choices) {
        plan << c.image << ',' << c.hand_rank << '\n';
        if (c.learned_rank != c.hand_rank) plan << c.image << ',' << c.learned_rank << '\n';
      }
      std::cout << "written " << plan_out << "\n";
    }
    return std::make_pair(campaign::wilson(hk, hn), campaign::wilson(lk, ln));
  };
  report("training split", train_rows, nullptr);
  auto [hand_ci, learned_ci] = report("test split", test_rows, nullptr);
  if (!evaluation_rows.empty())
    std::tie(hand_ci, learned_ci) = report("test split, judged by the evaluation run's trials", test_rows, &evaluation_rows);
  const bool wins = learned_ci.low > hand_ci.high;
  std::cout << (wins ? "the learned model beats the hand-set weights on the test split (intervals do not overlap)\n"
                     : "the learned model does not beat the hand-set weights on the test split (the intervals overlap "
                       "or it is worse): keep the hand-set weights as the default\n");

  if (!out_model.empty()) {
    std::ostringstream comment;
    comment << "Learned grasp quality (docs/grasp-search.md, \"Learned quality\"), written by agarre-grasp-quality-fit "
               "from "
            << train_rows.size() << " trials of " << train_names.size() << " classes.";
    std::ostringstream l2_text;
    l2_text << l2;
    const std::string xml = grasp::quality_model_xml(
        model, comment.str(), joined(train_names), joined(test_names),
        {{"trials", std::to_string(train_rows.size())}, {"held", std::to_string(train_held)}, {"l2", l2_text.str()},
         {"beats_hand_set_on_test", wins ? "yes" : "no"}});
    std::ofstream out(out_model);
    out << xml;
    if (!out) {
      std::cerr << "cannot write " << out_model << "\n";
      return 1;
    }
    std::cout << "written " << out_model << "\n";
  }
  return 0;
}
