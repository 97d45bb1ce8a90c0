#include "agarre/control/servo_monitor.hpp"

#include <cmath>
#include <sstream>

namespace agarre::control {

std::string validation_error(const ConvergenceCriteria& c) {
  std::ostringstream out;
  if (!(std::isfinite(c.converged_error_px) && c.converged_error_px > 0.0)) {
    out << "convergence: converged_error_px must be positive and finite, got " << c.converged_error_px;
  } else if (c.converged_cycles < 1) {
    out << "convergence: converged_cycles must be at least 1, got " << c.converged_cycles;
  } else if (c.diverging_cycles < 1) {
    out << "convergence: diverging_cycles must be at least 1, got " << c.diverging_cycles;
  } else if (!(std::isfinite(c.diverging_min_growth) && c.diverging_min_growth >= 0.0)) {
    out << "convergence: diverging_min_growth must be finite and >= 0, got " << c.diverging_min_growth;
  } else if (!(std::isfinite(c.settled_error_px) && c.settled_error_px >= 0.0)) {
    out << "convergence: settled_error_px must be finite and >= 0, got " << c.settled_error_px;
  } else if (c.settled_cycles < 1) {
    out << "convergence: settled_cycles must be at least 1, got " << c.settled_cycles;
  } else if (!(std::isfinite(c.settled_improvement_px) && c.settled_improvement_px >= 0.0)) {
    out << "convergence: settled_improvement_px must be finite and >= 0, got " << c.settled_improvement_px;
  }
  return out.str();
}

const char* to_string(ErrorTrend trend) {
  switch (trend) {
    case ErrorTrend::approaching:
      return "approaching";
    case ErrorTrend::converged:
      return "converged";
    case ErrorTrend::diverging:
      return "diverging";
  }
  return "unknown";
}

ServoMonitor::ServoMonitor(ConvergenceCriteria criteria) : criteria_(criteria) {}

void ServoMonitor::reset() {
  last_error_px_ = -1.0;
  below_ = 0;
  growing_ = 0;
  best_error_px_ = -1.0;
  stalled_ = 0;
  settled_ = false;
}

ErrorTrend ServoMonitor::update(double error_px) {
  below_ = error_px <= criteria_.converged_error_px ? below_ + 1 : 0;
  // Growth below the convergence threshold is noise around the target, not divergence.
  const bool grew = last_error_px_ >= 0.0 && error_px > criteria_.converged_error_px &&
                    error_px > last_error_px_ * (1.0 + criteria_.diverging_min_growth);
  growing_ = grew ? growing_ + 1 : 0;
  last_error_px_ = error_px;
  if (best_error_px_ < 0.0 || error_px < best_error_px_ - criteria_.settled_improvement_px) {
    best_error_px_ = error_px;
    stalled_ = 0;
  } else {
    ++stalled_;
  }
  settled_ = false;
  if (below_ >= criteria_.converged_cycles) return ErrorTrend::converged;
  if (criteria_.settled_error_px > 0.0 && error_px <= criteria_.settled_error_px &&
      stalled_ >= criteria_.settled_cycles) {
    settled_ = true;
    return ErrorTrend::converged;
  }
  if (growing_ >= criteria_.diverging_cycles) return ErrorTrend::diverging;
  return ErrorTrend::approaching;
}

}  // namespace agarre::control
