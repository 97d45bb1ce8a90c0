// Issue 7's scripted grasp over the object library: no vision, ground-truth grasp points. The
// points are the best squeezing grasp the thesis's grasp search (§5.2, algorithm 5.1) finds on
// the object's true outline, drawn at 0.25 mm per pixel; an object "fits the gripper" when the
// search finds a feasible squeezing grasp on its external contour within the opening. Every object that fits must be
// held after descend, close, lift 10 cm, hold 2 s and carry 10 cm sideways (floating gripper).
#include <catch2/catch.hpp>

#include <set>

#include "agarre/grasp_trials/grasp_trial.hpp"
#include "agarre/sim/object_file.hpp"

using namespace agarre;
using namespace agarre::sim;

namespace {

// Known, explained exceptions (docs/sim.md "Object library"); the test fails when one goes away
// too, so that the list stays true.
// - gear_12: the best squeezing grasp runs between two tooth tips off the centre line; the pads
//   touch single teeth and the gear turns in the hand.
const std::set<std::string> kKnownMisses = {"gear_12"};
// - cross, t_shape: the thesis's evaluation (table 5.2) does not check that a 2 cm pad clears the
//   object's other parts; the grasp across the stem next to the bar lands a pad on the bar, which
//   the fingers press into on the way down (the object is held nonetheless).
const std::set<std::string> kKnownPadCollisions = {"cross", "t_shape"};

}  // namespace

TEST_CASE("every library object that fits the gripper is held at the thesis's grasp", "[grasp][library]") {
  const ObjectLibrary library = load_object_library(AGARRE_SIM_DIR_FOR_TESTS "/objects");
  INFO(library.errors.size() << " library errors");
  REQUIRE(library.errors.empty());
  REQUIRE(library.objects.size() >= 30);
  int fitted = 0, held = 0;
  std::string misses, unfit, deep, unexpected;
  for (const ObjectModel& model : library.objects) {
    // The best squeezing candidate on the external contour within the opening, if any.
    const auto search = grasp_trials::search_true_outline(model);
    if (!search || search->candidates.empty()) {
      unfit += " " + model.name;
      continue;
    }
    const std::pair<Eigen::Vector2d, Eigen::Vector2d> grasp{search->candidates.front().point1_m,
                                                            search->candidates.front().point2_m};
    ++fitted;
    grasp_trials::TrialSetup setup;
    setup.urdf_path = AGARRE_SIM_DIR_FOR_TESTS "/robots/agarre_arm.urdf";
    grasp_trials::TrialPerturbation nominal;
    nominal.friction = model.friction;
    std::string error;
    const auto outcome = grasp_trials::run_grasp_trial(model, grasp.first, grasp.second, nominal, setup, &error);
    INFO(model.name << ": " << error);
    REQUIRE(outcome);
    const ScriptedGraspOutcome& out = *outcome;
    if ((out.max_penetration_mm >= 1.5) != (kKnownPadCollisions.count(model.name) > 0))
      deep += " " + model.name + " (" + std::to_string(out.max_penetration_mm) + " mm)";
    if (out.held != (kKnownMisses.count(model.name) == 0)) unexpected += " " + model.name;
    if (out.held) {
      ++held;
    } else {
      misses += " " + model.name + " (" + out.reason + ", slip " + std::to_string(out.slip_mm) + " mm, grasp (" +
                std::to_string(grasp.first.x()) + ", " + std::to_string(grasp.first.y()) + ") (" +
                std::to_string(grasp.second.x()) + ", " + std::to_string(grasp.second.y()) + "), penetration " +
                std::to_string(out.max_penetration_mm) + " mm, width " + std::to_string(out.closed_width_m) + ")";
    }
  }
  INFO(held << " of " << fitted << " fitting objects held; not held:" << misses << "; no squeezing grasp within the opening:" << unfit);
  INFO("penetration other than expected (deeper than 1.5 mm exactly for the known pad collisions):" << deep);
  INFO("held or not held other than expected:" << unexpected);
  CHECK(deep.empty());
  CHECK(unexpected.empty());
  CHECK(fitted >= 35);
  CHECK(held == fitted - static_cast<int>(kKnownMisses.size()));
}
