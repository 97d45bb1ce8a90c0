// From a baseline's contacts to the value grasp.search and tracking.grasp_tracker give on their
// `grasp` port (grasp::SelectedGrasp: the description of thesis table 5.1 and the evaluation of
// table 5.2), so that the rest of the grasp approach cannot tell the methods apart; and the
// ordering of the two points from one image to the next (the control law matches point 1 with
// point 1).
#pragma once

#include <optional>
#include <string>

#include "agarre/baselines/baseline_grasps.hpp"
#include "agarre/grasp/grasp_evaluation.hpp"
#include "agarre/grasp/search_summary.hpp"

namespace agarre::baselines {

// nullopt, with the reason in `why`, when the description or the evaluation cannot be built.
std::optional<grasp::SelectedGrasp> describe_pair(const vision::ObjectDescription& object, const ContactPair& pair,
                                                  const grasp::EvaluationParams& params, std::string& why);

// Swaps the pair's two contacts when that brings them nearer to the previous points.
void order_like(ContactPair& pair, cv::Point2d previous1, cv::Point2d previous2);

}  // namespace agarre::baselines
