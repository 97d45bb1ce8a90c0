// The grasp search's parameters (thesis §5.2) as a component declares them, for every component
// that runs a grasp search (grasp.search, tracking.grasp_tracker), so that they read the same in
// XML. `declare` is the component's declare_parameter (protected), passed as a lambda:
//   declare_search_parameters([this](auto&&... a) -> ParamSpec& { return declare_parameter(a...); }, search_);
// and at configure: if (auto error = search_.resolve()) return Status::refuse(*error);
#pragma once

#include <memory>
#include <optional>
#include <stdexcept>
#include <string>
#include <string_view>
#include <utility>

#include "agarre/grasp/grasp_search.hpp"
#include "agarre/grasp/gripper.hpp"
#include "agarre/grasp/learned_quality.hpp"

namespace agarre::grasp {

struct SearchParameterValues {
  SearchParams params;
  std::string curvature;
  double finger_width_px = 10.0;
  double finger_width_m = 0.015;
  double depth_m = 1.0;
  double focal_length_px = 666.67;
  double max_opening_m = 0.0;  // 0: the opening is max_opening_px
  double pad_width_m = 0.02;   // the finger pads' footprint (params.check_finger_pads), on the object
  double pad_thickness_m = 0.01;
  double pad_clearance_m = 0.007;
  std::string quality_model;   // a learned quality's data file; empty: the hand-set weights

  // The gripper with its largest opening projected at `depth` when max_opening_m is set (the
  // object grows on the image as the camera approaches it), and its pads when they are checked;
  // else the resolved one.
  GripperModel gripper_at_depth(double depth) const {
    GripperModel gripper = params.evaluation.gripper;
    if (max_opening_m > 0.0) gripper.max_opening_px = projected_width_px(max_opening_m, depth, focal_length_px);
    if (params.check_finger_pads) {
      gripper.pad_width_px = projected_width_px(pad_width_m, depth, focal_length_px);
      gripper.pad_reach_px = projected_width_px(pad_clearance_m + pad_thickness_m, depth, focal_length_px);
    }
    return gripper;
  }
  // Whether the gripper seen on the image changes with the object's depth.
  bool follows_depth() const { return max_opening_m > 0.0 || params.check_finger_pads; }

  // Fills the derived fields of `params` and validates it; the library's message, in the
  // parameters' names, when a value is refused.
  std::optional<std::string> resolve() {
    params.evaluation.measure = curvature == "k_cosine" ? CurvatureMeasure::k_cosine : CurvatureMeasure::k_torsion;
    try {
      params.evaluation.gripper.finger_width_px =
          finger_width_px > 0.0 ? finger_width_px : projected_width_px(finger_width_m, depth_m, focal_length_px);
      params.evaluation.gripper = gripper_at_depth(depth_m);
      validate(params);
    } catch (const std::invalid_argument& e) {
      return parameter_names(e.what());
    }
    params.learned_quality.reset();
    if (!quality_model.empty()) {
      QualityModelLoad load = load_quality_model(quality_model);
      if (!load.model) {
        std::string message = "parameter 'quality_model': the file is refused:";
        for (const std::string& error : load.errors) message += "\n  " + error;
        return message;
      }
      params.learned_quality = std::make_shared<const LearnedQuality>(std::move(*load.model));
    }
    return std::nullopt;
  }

  // The library names its fields (thresholds.beta_deg, gripper.max_opening_px, weights.alpha);
  // a user sees the component's parameter names (beta_deg, max_opening_px, weight_alpha).
  static std::string parameter_names(std::string message) {
    static const std::pair<const char*, const char*> renames[] = {
        {"thresholds.", ""}, {"gripper.", ""}, {"weights.", "weight_"}};
    for (const auto& [from, to] : renames)
      for (auto at = message.find(from); at != std::string::npos; at = message.find(from, at))
        message.replace(at, std::string_view(from).size(), to);
    return message;
  }
};

template <class Declare>
void declare_search_parameters(Declare&& declare, SearchParameterValues& v) {
  CriteriaThresholds& thresholds = v.params.evaluation.thresholds;
  declare("alpha_deg", thresholds.alpha_deg, 160.0,
          "Gripper adaptation threshold: a contact's contour angle (180 = flat) must be at least this; "
          "points at least this flat form the grasp regions")
      .range(1.0, 179.0)
      .units("deg");
  declare("beta_deg", thresholds.beta_deg, 10.0,
          "Force-closure threshold: largest angle between a contact normal and the grasp line "
          "(friction coefficient tan beta); compatible regions are opposed within 180 +/- 2 beta")
      .range(0.1, 44.9)
      .units("deg");
  declare("gamma_px", thresholds.gamma_px, 25.0, "Largest distance from the grasp line to the silhouette's centroid")
      .range(0.1, 1e6)
      .units("px");
  QualityWeights& weights = v.params.evaluation.weights;
  declare("weight_alpha", weights.alpha, 1.0, "Weight of the normalised curvature value in the global quality")
      .range(0.0, 1000.0);
  declare("weight_beta", weights.beta, 1.0, "Weight of the normalised force-closure value in the global quality")
      .range(0.0, 1000.0);
  declare("weight_gamma", weights.gamma, 1.0, "Weight of the normalised distance-to-centroid value in the global quality")
      .range(0.0, 1000.0);
  declare("curvature", v.curvature, std::string("k_torsion"),
          "Curvature measure: k_torsion (angle between the averages of the k points before and after, "
          "eq. 5.2) or k_cosine (angle between the k-th points before and after)")
      .one_of({"k_torsion", "k_cosine"});
  declare("k", v.params.evaluation.k, 0,
          "Neighbourhood of the curvature, points on each side; 0: half the finger width in pixels")
      .range(0, 1000)
      .units("contour points");
  declare("finger_width_px", v.finger_width_px, 10.0,
          "Fingertip width projected on the image; 0: finger_width_m * focal_length_px / depth_m")
      .range(0.0, 10000.0)
      .units("px");
  declare("finger_width_m", v.finger_width_m, 0.015, "Fingertip width, used when finger_width_px is 0")
      .range(1e-6, 10.0)
      .units("m");
  declare("depth_m", v.depth_m, 1.0,
          "Distance from the camera to the object's plane, used when finger_width_px is 0 and to project "
          "max_opening_m (a tracker's depth_m input replaces it once it has a value)")
      .range(1e-3, 1000.0)
      .units("m");
  declare("focal_length_px", v.focal_length_px, 666.67, "Camera focal length in pixels (fx), used when finger_width_px is 0")
      .range(1.0, 1e6)
      .units("px");
  GripperModel& gripper = v.params.evaluation.gripper;
  declare("min_opening_px", gripper.min_opening_px, 0.0, "Smallest feasible distance between the two contacts on the image")
      .range(0.0, 1e6)
      .units("px");
  declare("max_opening_px", gripper.max_opening_px, 1000.0,
          "Largest feasible distance between the two contacts on the image (the gripper's opening)")
      .range(0.0, 1e6)
      .units("px");
  declare("max_opening_m", v.max_opening_m, 0.0,
          "Largest feasible distance between the two contacts on the object, projected at depth_m like the finger; "
          "0: max_opening_px")
      .range(0.0, 100.0)
      .units("m");
  declare("max_region_turn_deg", v.params.max_region_turn_deg, 20.0,
          "A grasp region ends when its normals' directions spread over more than this (figure 5.4)")
      .range(0.1, 360.0)
      .units("deg");
  declare("min_region_points", v.params.min_region_points, 5, "Shorter runs of flat points are no region")
      .range(1, 100000)
      .units("contour points");
  declare("refine_radius_points", v.params.refine_radius_points, 8,
          "Refinement: contact points tried on each side of each region's neighbourhood centre")
      .range(0, 100000)
      .units("contour points");
  declare("exhaustive_refinement", v.params.exhaustive_refinement, false,
          "Refinement: try every pair of points of the two regions (slower, finds better contacts)");
  declare("facing_point_contacts", v.params.facing_point_contacts, false,
          "When no two regions give a feasible grasp, pair each region with the contour's point facing it across "
          "the object (a corner: a triangle's side against its opposite corner); a departure from the thesis");
  declare("finger_pads", v.params.check_finger_pads, false,
          "Keep only grasps whose finger pads meet the silhouette at their contacts alone: each pad's rectangle "
          "(pad_width_m across the grasp line, from the contact out to pad_clearance_m + pad_thickness_m) swept as "
          "the finger comes down and closes; when no grasp is clear, the best one anyway, said in the status; "
          "a departure from the thesis (docs/grasp-search.md, \"Finger pads\")");
  declare("pad_width_m", v.pad_width_m, 0.02,
          "finger_pads: a pad's width across the grasp line, projected at depth_m like max_opening_m")
      .range(1e-4, 1.0)
      .units("m");
  declare("pad_thickness_m", v.pad_thickness_m, 0.01, "finger_pads: a finger's thickness along the grasp line")
      .range(0.0, 1.0)
      .units("m");
  declare("pad_clearance_m", v.pad_clearance_m, 0.007,
          "finger_pads: how far outside its contact a pad comes down (the final close's opening margin and lateral "
          "error, each side)")
      .range(0.0, 1.0)
      .units("m");
  declare("quality_model", v.quality_model, std::string(),
          "Data file of a grasp quality learned from physical trials (docs/grasp-search.md, \"Learned quality\"), "
          "relative to the current directory: it ranks the candidates instead of the weighted quality; empty: the "
          "hand-set weights");
}

}  // namespace agarre::grasp
