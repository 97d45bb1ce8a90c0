#include "agarre/control/velocity_limits.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>

namespace agarre::control {

std::string validation_error(const VelocityLimits& l) {
  const std::pair<const char*, double> fields[] = {
      {"max_linear_speed_m_s", l.max_linear_speed_m_s},
      {"max_angular_speed_rad_s", l.max_angular_speed_rad_s},
      {"max_linear_acceleration_m_s2", l.max_linear_acceleration_m_s2},
      {"max_angular_acceleration_rad_s2", l.max_angular_acceleration_rad_s2},
  };
  for (const auto& [name, value] : fields) {
    if (!(std::isfinite(value) && value >= 0.0)) {
      std::ostringstream out;
      out << "limits: " << name << " must be finite and >= 0 (0: no limit), got " << value;
      return out.str();
    }
  }
  return {};
}

namespace {

// The factor in (0, 1] that brings |v| within `limit` (0: no limit).
double scale_for(double norm, double limit) { return limit > 0.0 && norm > limit ? limit / norm : 1.0; }

}  // namespace

LimitedTwist limit_twist(const Twist& desired, const Twist& previous, const VelocityLimits& limits, double period_s) {
  LimitedTwist out;
  const double speed_scale = std::min(scale_for(desired.head<3>().norm(), limits.max_linear_speed_m_s),
                                      scale_for(desired.tail<3>().norm(), limits.max_angular_speed_rad_s));
  out.twist = desired * speed_scale;
  out.speed_limited = speed_scale < 1.0;

  const Twist change = out.twist - previous;
  const double accel_scale =
      std::min(scale_for(change.head<3>().norm(), limits.max_linear_acceleration_m_s2 * period_s),
               scale_for(change.tail<3>().norm(), limits.max_angular_acceleration_rad_s2 * period_s));
  if (accel_scale < 1.0) {
    out.twist = previous + change * accel_scale;
    out.acceleration_limited = true;
  }
  return out;
}

}  // namespace agarre::control
