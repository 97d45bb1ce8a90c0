// Velocity and acceleration limits of the end-effector command. Not in the thesis; a real arm
// needs them. Every limit scales the whole screw (or its change), never one component alone,
// so the direction in which the law reduces the error is kept.
#pragma once

#include <string>

#include "agarre/control/servo_dimensions.hpp"

namespace agarre::control {

// A limit of 0 means none.
struct VelocityLimits {
  double max_linear_speed_m_s = 0.0;          // |V|
  double max_angular_speed_rad_s = 0.0;       // |ω|
  double max_linear_acceleration_m_s2 = 0.0;  // |ΔV| / period
  double max_angular_acceleration_rad_s2 = 0.0;  // |Δω| / period
};

// Empty when usable: every limit finite and >= 0.
std::string validation_error(const VelocityLimits& limits);

struct LimitedTwist {
  Twist twist = Twist::Zero();
  bool speed_limited = false;
  bool acceleration_limited = false;
};

// `desired` bounded in speed, then its change from `previous` bounded by the accelerations
// times `period_s` (> 0). A convex step between two screws within the speed limits stays within
// them, so the result respects both.
LimitedTwist limit_twist(const Twist& desired, const Twist& previous, const VelocityLimits& limits,
                         double period_s);

}  // namespace agarre::control
