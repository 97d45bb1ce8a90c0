// The baselines' contacts as the grasp search's port value (baseline_selection.hpp).
#include "agarre/baselines/baseline_selection.hpp"

#include <cmath>
#include <utility>

#include "agarre/grasp/grasp_description.hpp"

namespace agarre::baselines {

std::optional<grasp::SelectedGrasp> describe_pair(const vision::ObjectDescription& object, const ContactPair& pair,
                                                  const grasp::EvaluationParams& params, std::string& why) {
  const auto description = grasp::GraspDescription::from_location(object, params.gripper, pair.first, pair.second);
  if (!description) {
    why = "the contacts do not describe a grasp on this object";
    return std::nullopt;
  }
  // The thesis's evaluation of the pair, reported beside the baseline's own score: the tracker
  // and the viewers read it; the baselines do not select by it.
  const auto evaluation = grasp::evaluate_grasp(object, pair.first, pair.second, params);
  if (!evaluation) {
    why = "the contacts cannot be evaluated (contour too short for k, or degenerate)";
    return std::nullopt;
  }
  grasp::SelectedGrasp out;
  grasp::summarize(*description, *evaluation, out);
  return out;
}

void order_like(ContactPair& pair, cv::Point2d previous1, cv::Point2d previous2) {
  const auto distance = [](cv::Point2d a, cv::Point2d b) { return std::hypot(a.x - b.x, a.y - b.y); };
  const double same = distance(pair.point1, previous1) + distance(pair.point2, previous2);
  const double swapped = distance(pair.point1, previous2) + distance(pair.point2, previous1);
  if (swapped < same) {
    std::swap(pair.first, pair.second);
    std::swap(pair.point1, pair.point2);
  }
}

}  // namespace agarre::baselines
