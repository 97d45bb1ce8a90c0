// The control law's target (servo_target.hpp) from the target generator's output: the target
// grasp points in both images, their depths in each camera frame, and the feasibility.
#pragma once

#include <optional>

#include "agarre/control/servo_target.hpp"
#include "agarre/control/target_generator.hpp"

namespace agarre::control {

// nullopt when the output has no target.
std::optional<ServoTarget> servo_target_from(const TargetGeneratorOutput& output);

}  // namespace agarre::control
