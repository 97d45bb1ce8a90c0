// One physical grasp trial on an object of the simulation (issue 7's scripted grasp, issue 24's
// learned quality, thesis §7.3): the thesis's grasp search (§5.2, algorithm 5.1) on the object's
// true outline drawn at a known scale, and the scripted grasp (descend, close, lift, hold,
// carry; floating gripper) at one of its candidates, with a perturbation of friction and aim.
#pragma once

#include <Eigen/Core>
#include <optional>
#include <string>
#include <vector>

#include "agarre/grasp/grasp_search.hpp"
#include "agarre/sim/object_model.hpp"
#include "agarre/sim/scripted_grasp.hpp"
#include "agarre/vision/object_description.hpp"

namespace agarre::grasp_trials {

// How the outline is seen: drawn from straight above at a fixed scale (y up in the object frame
// is up in the image), by a gripper with 2 cm pads (sim/robots/agarre_arm.urdf) and a 10 cm
// opening less the script's 1.5 cm margins.
struct OutlineView {
  double metres_per_pixel = 0.00025;
  double finger_width_m = 0.02;
  double max_grasp_width_m = 0.07;
};

// A candidate the fingers can execute from outside: squeezing, both contacts on the external
// contour (a contact on a hole's edge would need a finger inside the hole), within the opening.
struct OutsideCandidate {
  int search_index = 0;             // index in SearchResult::candidates (the search's order)
  Eigen::Vector2d point1_m, point2_m;  // object frame, metres
  grasp::GraspEvaluation evaluation;
};

struct OutlineSearch {
  vision::ObjectDescription object;  // the drawn outline, as the perception library extracts it
  grasp::SearchParams params;        // the search's parameters at this view
  grasp::SearchResult result;
  std::vector<OutsideCandidate> candidates;  // best first, in the search's order
};

// The search's parameters at `view` (finger width and opening in pixels), the rest `base`'s.
grasp::SearchParams search_params_at(const OutlineView& view, grasp::SearchParams base = {});

// The search on the model's true outline; nullopt when the drawn outline holds no object.
std::optional<OutlineSearch> search_true_outline(const sim::ObjectModel& model, const OutlineView& view = {},
                                                 const grasp::SearchParams& base = {});

// What a trial varies: the Coulomb coefficient of the object (the fingers' is 1, Bullet
// multiplies them), and the aim: both grasp points shifted across the grasp line and the line
// turned about their midpoint.
struct TrialPerturbation {
  double friction = 0.7;
  double lateral_offset_m = 0.0;
  double yaw_error_rad = 0.0;
};

struct TrialSetup {
  std::string urdf_path;  // the arm's URDF (its gripper floats)
  Eigen::Vector2d object_xy_m{0.5, 0.05};
  double start_tcp_height_m = 0.12;
  double settle_s = 0.3;
  sim::ScriptedGraspParams script;  // fingertip_height_m is set from the object's thickness
};

// The two grasp points moved by the perturbation's aim (friction aside), object frame.
std::pair<Eigen::Vector2d, Eigen::Vector2d> perturbed_points(const Eigen::Vector2d& p1, const Eigen::Vector2d& p2,
                                                              const TrialPerturbation& perturbation);

// A new world with the floating gripper and the object settled on the table, then the scripted
// grasp at the perturbed points. nullopt with `error` when the world, the robot or the object
// cannot be made.
std::optional<sim::ScriptedGraspOutcome> run_grasp_trial(const sim::ObjectModel& model, const Eigen::Vector2d& point1_m,
                                                         const Eigen::Vector2d& point2_m,
                                                         const TrialPerturbation& perturbation, const TrialSetup& setup,
                                                         std::string* error);

}  // namespace agarre::grasp_trials
