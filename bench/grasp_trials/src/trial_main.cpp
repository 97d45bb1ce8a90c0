// agarre-grasp-trials: labels candidate grasps by physical trials in the simulation (issue 24,
// thesis §7.3). For each silhouette of a folder, made an object by the campaign's rule, the grasp
// search runs on its true outline; a few of its candidates, the best ones and some ranked lower,
// are each tried several times with drawn friction and aim, and every trial is a row of a CSV:
// the candidate's measures and whether the object was held.
#include <CLI/CLI.hpp>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <map>
#include <numbers>

#include "agarre/campaign/silhouette_objects.hpp"
#include "agarre/grasp_trials/grasp_trial.hpp"
#include "agarre/grasp_trials/trial_draws.hpp"
#include "agarre/sim/object_file.hpp"

namespace fs = std::filesystem;
using namespace agarre;

namespace {

// "Bone-12.png" -> ("Bone", 12); an image without "-<number>" is its own class.
std::pair<std::string, int> class_and_number(const fs::path& image) {
  const std::string stem = image.stem().string();
  const auto dash = stem.rfind('-');
  if (dash == std::string::npos || dash + 1 == stem.size()) return {stem, 0};
  try {
    return {stem.substr(0, dash), std::stoi(stem.substr(dash + 1))};
  } catch (const std::exception&) {
    return {stem, 0};
  }
}

std::string csv_field(const std::string& text) {
  if (text.find_first_of(",\"\n") == std::string::npos) return text;
  std::string out = "\"";
  for (const char c : text) out += c == '"' ? std::string("\"\"") : std::string(1, c);
  return out + "\"";
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"Label candidate grasps by physical trials in the simulation (docs/grasp-search.md, \"Learned quality\")"};
  std::string images, out_csv, work_dir, urdf = AGARRE_GRASP_TRIALS_URDF;
  int per_class = 2, candidates = 8, top = 4, trials = 3;
  std::uint64_t seed = 1;
  grasp_trials::DrawRanges ranges;
  std::vector<std::string> only_classes;
  std::string plan_file;
  app.add_option("--images", images, "Folder of binary silhouette images named <class>-<n>.png")->required()->check(CLI::ExistingDirectory);
  app.add_option("--out", out_csv, "CSV of the trials, one row per trial")->required();
  app.add_option("--work", work_dir, "Folder for the object files (default: <out>.objects)");
  app.add_option("--per-class", per_class, "Images of each class, those with the lowest numbers")->check(CLI::Range(1, 1000));
  app.add_option("--candidates", candidates, "Candidates tried per image (K)")->check(CLI::Range(1, 1000));
  app.add_option("--top", top, "Of those, the search's best ones; the rest spread evenly over the lower ranks")->check(CLI::Range(0, 1000));
  app.add_option("--trials", trials, "Trials per candidate (R), each with its own draw")->check(CLI::Range(1, 1000));
  app.add_option("--seed", seed, "Seed of the draws (a trial's draw depends on the seed, image, rank and trial only)");
  app.add_option("--classes", only_classes, "Only these classes (default: every class)")->delimiter(',');
  app.add_option("--friction-min", ranges.friction_min, "Object friction drawn uniformly in [min, max]");
  app.add_option("--friction-max", ranges.friction_max);
  app.add_option("--offset-mm", ranges.max_lateral_offset_mm, "Grasp points shifted across the line, uniform in [-x, x] mm");
  app.add_option("--yaw-deg", ranges.max_yaw_error_deg, "Grasp line turned about its midpoint, uniform in [-x, x] deg");
  app.add_option("--plan", plan_file,
                 "CSV image,rank (agarre-grasp-quality-fit --plan-out): only these images and candidates, instead of "
                 "--per-class, --candidates and --top")
      ->check(CLI::ExistingFile);
  app.add_option("--urdf", urdf, "The arm's URDF (its gripper floats)")->check(CLI::ExistingFile);
  CLI11_PARSE(app, argc, argv);
  if (top > candidates) top = candidates;
  std::map<std::string, std::vector<int>> plan_ranks;  // image file name -> ranks
  if (!plan_file.empty()) {
    std::ifstream in(plan_file);
    std::string line;
    std::getline(in, line);  // header
    for (int number = 2; std::getline(in, line); ++number) {
      const auto comma = line.rfind(',');
      try {
        if (comma == std::string::npos) throw std::invalid_argument("no comma");
        plan_ranks[line.substr(0, comma)].push_back(std::stoi(line.substr(comma + 1)));
      } catch (const std::exception&) {
        std::cerr << plan_file << ":" << number << ": expected image,rank\n";
        return 2;
      }
    }
  }

  // The images: per class, the lowest numbers.
  std::map<std::string, std::vector<std::pair<int, fs::path>>> by_class;
  for (const auto& entry : fs::directory_iterator(images)) {
    if (!entry.is_regular_file()) continue;
    const auto [cls, number] = class_and_number(entry.path());
    if (!only_classes.empty() && std::find(only_classes.begin(), only_classes.end(), cls) == only_classes.end()) continue;
    if (!plan_file.empty() && !plan_ranks.count(entry.path().filename().string())) continue;
    by_class[cls].push_back({number, entry.path()});
  }
  const fs::path work = work_dir.empty() ? fs::path(out_csv + ".objects") : fs::path(work_dir);
  const fs::path staged = work / "images";
  fs::remove_all(staged);
  fs::create_directories(staged);
  std::map<std::string, std::string> class_of;  // object name -> class
  for (auto& [cls, list] : by_class) {
    std::sort(list.begin(), list.end());
    const int wanted = plan_file.empty() ? per_class : static_cast<int>(list.size());
    for (int i = 0; i < wanted && i < static_cast<int>(list.size()); ++i) {
      fs::create_symlink(fs::absolute(list[i].second), staged / list[i].second.filename());
      class_of[list[i].second.stem().string()] = cls;
    }
  }
  // The campaign's rule: 10 cm longest side, smaller when the narrowest width exceeds 9 cm.
  const campaign::SilhouetteObjects objects = campaign::write_silhouette_objects(staged, work / "objects");
  for (const auto& r : objects.rejected) std::cerr << "refused: " << r << "\n";
  for (const auto& s : objects.scaled_down) std::cerr << "scaled down: " << s << "\n";

  std::ofstream csv(out_csv);
  if (!csv) {
    std::cerr << "cannot write " << out_csv << "\n";
    return 1;
  }
  csv << "image,class,object,longest_side_m,min_width_m,object_size_px,max_opening_px,candidates_outside,rank,search_index,"
         "trial,friction,lateral_offset_mm,yaw_error_deg,alpha1_deg,alpha2_deg,beta1_deg,beta2_deg,gamma_px,opening_px,"
         "opening_m,failing,q_alpha,q_beta,q_gamma,quality,held,reason,slip_mm,closed_width_m,time_s\n";
  csv << std::setprecision(10);

  grasp_trials::TrialSetup setup;
  setup.urdf_path = urdf;
  const grasp_trials::OutlineView view;
  struct Plan {
    sim::ObjectModel model;
    grasp_trials::OutlineSearch search;
    std::vector<int> ranks;
  };
  std::vector<Plan> plans;
  int total = 0;
  for (const std::string& name : objects.objects) {
    const sim::ObjectLoad load = sim::load_object_file(work / "objects" / (name + ".xml"));
    if (!load.model) continue;
    auto search = grasp_trials::search_true_outline(*load.model, view);
    if (!search || search->candidates.empty()) {
      std::cerr << name << ": no squeezing candidate on the outline within the opening, skipped\n";
      continue;
    }
    Plan plan{*load.model, std::move(*search), {}};
    const int available = static_cast<int>(plan.search.candidates.size());
    if (plan_file.empty()) {
      plan.ranks = grasp_trials::ranks_to_try(available, candidates, top);
    } else {
      for (const int rank : plan_ranks[name + ".png"])
        if (rank >= 0 && rank < available) plan.ranks.push_back(rank);
    }
    total += static_cast<int>(plan.ranks.size()) * trials;
    plans.push_back(std::move(plan));
  }
  std::cerr << plans.size() << " objects, " << total << " trials\n";

  const auto start = std::chrono::steady_clock::now();
  int done = 0, held_count = 0;
  for (const Plan& plan : plans) {
    const std::string& name = plan.model.name;
    const std::string image = name + ".png";
    const std::string cls = class_of.count(name) ? class_of.at(name) : class_and_number(image).first;
    const double size_px = std::sqrt(std::max(0.0, plan.search.object.moments.area_px2));
    const double longest = std::max(plan.model.size_m.x(), plan.model.size_m.y());
    for (const int rank : plan.ranks) {
      const grasp_trials::OutsideCandidate& c = plan.search.candidates[static_cast<std::size_t>(rank)];
      const grasp::GraspEvaluation& e = c.evaluation;
      for (int t = 0; t < trials; ++t) {
        const grasp_trials::TrialPerturbation p = grasp_trials::draw_perturbation(seed, name, rank, t, ranges);
        std::string error;
        const auto outcome = grasp_trials::run_grasp_trial(plan.model, c.point1_m, c.point2_m, p, setup, &error);
        if (!outcome) {
          std::cerr << name << ": " << error << "\n";
          return 1;
        }
        ++done;
        held_count += outcome->held ? 1 : 0;
        csv << csv_field(image) << ',' << csv_field(cls) << ',' << name << ',' << longest << ',' << plan.model.min_width_m
            << ',' << size_px << ',' << plan.search.params.evaluation.gripper.max_opening_px << ','
            << plan.search.candidates.size() << ',' << rank << ',' << c.search_index << ',' << t << ',' << p.friction << ','
            << p.lateral_offset_m * 1000.0 << ',' << p.yaw_error_rad * 180.0 / std::numbers::pi << ',' << e.alpha1_deg << ','
            << e.alpha2_deg << ',' << e.beta1_deg << ',' << e.beta2_deg << ',' << e.gamma_px << ',' << e.opening_px << ','
            << e.opening_px * view.metres_per_pixel << ',' << e.failing << ',' << e.q_alpha << ',' << e.q_beta << ','
            << e.q_gamma << ',' << e.quality << ',' << (outcome->held ? 1 : 0) << ',' << csv_field(outcome->reason) << ','
            << outcome->slip_mm << ',' << outcome->closed_width_m << ',' << outcome->time_end_s << '\n';
        csv.flush();
        const double elapsed = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
        std::cerr << "[" << done << "/" << total << "] " << name << " rank " << rank << " trial " << t << ": "
                  << (outcome->held ? "held" : "not held (" + outcome->reason + ")") << "; " << held_count << " held, "
                  << std::fixed << std::setprecision(2) << elapsed / done << " s per trial, "
                  << std::setprecision(0) << elapsed / done * (total - done) << " s left" << std::defaultfloat
                  << std::setprecision(6) << "\n";
      }
    }
  }
  std::cerr << done << " trials, " << held_count << " held, written to " << out_csv << "\n";
  return 0;
}
