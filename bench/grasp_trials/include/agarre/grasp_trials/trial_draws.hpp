// What the grasp trials draw and which candidates they try (docs/grasp-search.md, "Learned
// quality"): a trial's perturbation depends only on the seed, the object, the candidate's rank
// and the trial's number, so that a run is reproduced trial by trial whatever else it contains.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "agarre/grasp_trials/grasp_trial.hpp"

namespace agarre::grasp_trials {

struct DrawRanges {
  double friction_min = 0.3;
  double friction_max = 1.2;
  double max_lateral_offset_mm = 3.0;  // uniform in [-x, x]
  double max_yaw_error_deg = 5.0;      // uniform in [-x, x]
};

TrialPerturbation draw_perturbation(std::uint64_t seed, const std::string& object, int rank, int trial,
                                    const DrawRanges& ranges);

// Which of `available` candidates (ranked 0 best) to try: the `top` best, then the rest of
// `wanted` spread evenly over the lower ranks, the last one included; fewer when there are fewer.
std::vector<int> ranks_to_try(int available, int wanted, int top);

}  // namespace agarre::grasp_trials
