// Parameters of the control law (thesis §6.5.3) with their validation, for a thin component:
// every field has a default, validation_error() says in a sentence what is wrong.
#pragma once

#include <optional>
#include <string>

#include "agarre/control/adaptive_gain.hpp"
#include "agarre/control/servo_dimensions.hpp"
#include "agarre/control/servo_monitor.hpp"
#include "agarre/control/velocity_limits.hpp"

namespace agarre::control {

struct ControlLawParams {
  DofMode dof = DofMode::four;  // §6.3.3: the thesis's law has four
  double gain = 0.5;            // λ of eq. 6.34, 1/s (used when `adaptive_gain` is not set)
  std::optional<AdaptiveGain> adaptive_gain;  // λ(x) instead of a constant λ
  bool smooth_features = true;  // s̄(t) = (s(t) + s(t-1)) / 2, eq. 6.33
  // Singular values below this fraction of the largest are dropped from L^† (eq. 6.21).
  double singular_value_threshold = 1e-6;
  double period_s = 0.04;  // control period, for the acceleration limits
  VelocityLimits limits;
  ConvergenceCriteria convergence;
};

// Empty when usable; otherwise the first problem, naming the field and the valid range
// ("gain must be positive and finite, got -1").
std::string validation_error(const ControlLawParams& params);

}  // namespace agarre::control
