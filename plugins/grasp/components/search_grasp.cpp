// The grasp search (thesis §5.2.7, algorithm 5.1) as a filter.
//
//            +----------------+
//   object ->|  grasp.search  |--> grasp, candidates, status
//            +----------------+
// An object gives every candidate (present even when there is none) and a status line; the
// selected grasp only when the search found a feasible one. No object, no outputs. When a
// search finds no grasp after one was found, `infeasible` is raised once (like
// vision.select_object's `lost`), and the failure is logged when it starts or changes.
#include <cstdio>
#include <memory>
#include <stdexcept>
#include <string>
#include <string_view>
#include <utility>

#include "agarre/grasp/grasp_search.hpp"
#include "agarre/grasp/port_types.hpp"
#include "agarre/plugin.hpp"
#include "agarre/vision/port_types.hpp"
#include "agarre/failure_log.hpp"

namespace agarre::grasp {
namespace {

// The library names its fields (thresholds.beta_deg, gripper.max_opening_px, weights.alpha);
// a user sees this component's parameter names (beta_deg, max_opening_px, weight_alpha).
std::string parameter_names(std::string message) {
  static const std::pair<const char*, const char*> renames[] = {
      {"thresholds.", ""}, {"gripper.", ""}, {"weights.", "weight_"}};
  for (const auto& [from, to] : renames)
    for (auto at = message.find(from); at != std::string::npos; at = message.find(from, at))
      message.replace(at, std::string_view(from).size(), to);
  return message;
}

class SearchGrasp final : public Component {
 public:
  SearchGrasp() {
    CriteriaThresholds& thresholds = params_.evaluation.thresholds;
    declare_parameter("alpha_deg", thresholds.alpha_deg, 160.0,
                      "Gripper adaptation threshold: a contact's contour angle (180 = flat) must be at least this; "
                      "points at least this flat form the grasp regions")
        .range(1.0, 179.0)
        .units("deg");
    declare_parameter("beta_deg", thresholds.beta_deg, 10.0,
                      "Force-closure threshold: largest angle between a contact normal and the grasp line "
                      "(friction coefficient tan beta); compatible regions are opposed within 180 +/- 2 beta")
        .range(0.1, 44.9)
        .units("deg");
    declare_parameter("gamma_px", thresholds.gamma_px, 25.0,
                      "Largest distance from the grasp line to the silhouette's centroid")
        .range(0.1, 1e6)
        .units("px");
    QualityWeights& weights = params_.evaluation.weights;
    declare_parameter("weight_alpha", weights.alpha, 1.0, "Weight of the normalised curvature value in the global quality")
        .range(0.0, 1000.0);
    declare_parameter("weight_beta", weights.beta, 1.0, "Weight of the normalised force-closure value in the global quality")
        .range(0.0, 1000.0);
    declare_parameter("weight_gamma", weights.gamma, 1.0,
                      "Weight of the normalised distance-to-centroid value in the global quality")
        .range(0.0, 1000.0);
    declare_parameter("curvature", curvature_, std::string("k_torsion"),
                      "Curvature measure: k_torsion (angle between the averages of the k points before and after, "
                      "eq. 5.2) or k_cosine (angle between the k-th points before and after)")
        .one_of({"k_torsion", "k_cosine"});
    declare_parameter("k", params_.evaluation.k, 0,
                      "Neighbourhood of the curvature, points on each side; 0: half the finger width in pixels")
        .range(0, 1000)
        .units("contour points");
    declare_parameter("finger_width_px", finger_width_px_, 10.0,
                      "Fingertip width projected on the image; 0: finger_width_m * focal_length_px / depth_m")
        .range(0.0, 10000.0)
        .units("px");
    declare_parameter("finger_width_m", finger_width_m_, 0.015, "Fingertip width, used when finger_width_px is 0")
        .range(1e-6, 10.0)
        .units("m");
    declare_parameter("depth_m", depth_m_, 1.0,
                      "Distance from the camera to the object's plane, used when finger_width_px is 0")
        .range(1e-3, 1000.0)
        .units("m");
    declare_parameter("focal_length_px", focal_length_px_, 666.67,
                      "Camera focal length in pixels (fx), used when finger_width_px is 0")
        .range(1.0, 1e6)
        .units("px");
    GripperModel& gripper = params_.evaluation.gripper;
    declare_parameter("min_opening_px", gripper.min_opening_px, 0.0,
                      "Smallest feasible distance between the two contacts on the image")
        .range(0.0, 1e6)
        .units("px");
    declare_parameter("max_opening_px", gripper.max_opening_px, 1000.0,
                      "Largest feasible distance between the two contacts on the image (the gripper's opening)")
        .range(0.0, 1e6)
        .units("px");
    declare_parameter("max_region_turn_deg", params_.max_region_turn_deg, 20.0,
                      "A grasp region ends when its normals' directions spread over more than this (figure 5.4)")
        .range(0.1, 360.0)
        .units("deg");
    declare_parameter("min_region_points", params_.min_region_points, 5, "Shorter runs of flat points are no region")
        .range(1, 100000)
        .units("contour points");
    declare_parameter("refine_radius_points", params_.refine_radius_points, 8,
                      "Refinement: contact points tried on each side of each region's neighbourhood centre")
        .range(0, 100000)
        .units("contour points");
    declare_parameter("exhaustive_refinement", params_.exhaustive_refinement, false,
                      "Refinement: try every pair of points of the two regions (slower, finds better contacts)");
  }

  Status configure() override {
    params_.evaluation.measure = curvature_ == "k_cosine" ? CurvatureMeasure::k_cosine : CurvatureMeasure::k_torsion;
    GripperModel& gripper = params_.evaluation.gripper;
    try {
      gripper.finger_width_px = finger_width_px_ > 0.0 ? finger_width_px_
                                                       : projected_width_px(finger_width_m_, depth_m_, focal_length_px_);
      searcher_ = std::make_unique<GraspSearcher>(params_);
    } catch (const std::invalid_argument& e) {
      return Status::refuse(parameter_names(e.what()));
    }
    return Status::success();
  }

  void step(const StepContext& ctx) override {
    const vision::ObjectDescription* object = object_.get();
    if (object == nullptr) return;  // nothing to search: no news
    const double time_s = object_.stamp().time_s;
    const SearchStatus status = searcher_->search(*object, result_);
    collect_candidates(*object, result_, candidates_.write_at(time_s));
    std::string& line = status_.write_at(time_s);
    line.assign(to_string(status));
    if (status != SearchStatus::ok || !result_.best) {
      line += ": " + result_.reason;
      if (found_) ctx.raise(signal::infeasible, line);
      found_ = false;
      failures_.failed(line);
      return;
    }
    const GraspEvaluation& best = result_.candidates.front().evaluation;
    char text[120];
    std::snprintf(text, sizeof text, ": %s grasp, quality %.4f, %d of 5 tests fail, best of %zu candidates",
                  std::string(to_string(best.type)).c_str(), best.quality, best.failing, result_.candidates.size());
    line += text;
    summarize(*result_.best, best, grasp_.write_at(time_s));
    found_ = true;
    failures_.succeeded();
  }

 private:
  Input<vision::ObjectDescription>& object_ =
      declare_input<vision::ObjectDescription>("object", "The object to grasp: contours with holes, clockwise, and moments");
  Output<SelectedGrasp>& grasp_ = declare_output<SelectedGrasp>(
      "grasp", "The best feasible grasp: contacts, location/RRP/relative coordinates, type, evaluation; absent when none");
  Output<GraspCandidates>& candidates_ = declare_output<GraspCandidates>(
      "candidates", "Every candidate grasp, best first, with the grasp regions; present whenever an object came");
  Output<std::string>& status_ = declare_output<std::string>(
      "status", "The search status ('ok', 'no compatible pair of regions', ...) and a sentence");

  SearchParams params_;
  std::string curvature_;
  double finger_width_px_ = 10.0;
  double finger_width_m_ = 0.015;
  double depth_m_ = 1.0;
  double focal_length_px_ = 666.67;
  std::unique_ptr<GraspSearcher> searcher_;
  SearchResult result_;  // reused between cycles
  bool found_ = false;   // the last search found a grasp: `infeasible` is raised once per loss
  FailureLog failures_{*this};
};

}  // namespace
}  // namespace agarre::grasp

AGARRE_COMPONENT(agarre::grasp::SearchGrasp, "grasp.search",
                 "Grasp regions, compatible pairs, refined and evaluated candidate grasps and the best one, on an "
                 "object's contours (thesis §5.2.7).")
