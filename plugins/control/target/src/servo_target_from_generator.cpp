#include "agarre/control/servo_target_from_generator.hpp"

namespace agarre::control {

std::optional<ServoTarget> servo_target_from(const TargetGeneratorOutput& output) {
  if (!output.has_target) return std::nullopt;
  ServoTarget t;
  t.point_count = kGraspPointCount;
  for (std::size_t i = 0; i < 2; ++i) {
    t.points[i].pixels = {output.left.grasp[i].pixel, output.right.grasp[i].pixel};
    t.points[i].left_depth_m = output.left.grasp_m[i].z();
    t.points[i].right_depth_m = output.right.grasp_m[i].z();
  }
  t.feasible = output.feasibility.feasible();
  return t;
}

}  // namespace agarre::control
