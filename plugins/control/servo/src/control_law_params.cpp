#include "agarre/control/control_law_params.hpp"

#include <cmath>
#include <sstream>

namespace agarre::control {

std::string validation_error(const ControlLawParams& p) {
  std::ostringstream out;
  if (!p.adaptive_gain && !(std::isfinite(p.gain) && p.gain > 0.0)) {
    out << "gain must be positive and finite, got " << p.gain;
  } else if (!(std::isfinite(p.singular_value_threshold) && p.singular_value_threshold > 0.0 &&
               p.singular_value_threshold < 1.0)) {
    out << "singular_value_threshold must be in (0, 1), got " << p.singular_value_threshold;
  } else if (!(std::isfinite(p.period_s) && p.period_s > 0.0)) {
    out << "period_s must be positive and finite, got " << p.period_s;
  }
  if (!out.str().empty()) return out.str();
  if (p.adaptive_gain) {
    if (std::string e = validation_error(*p.adaptive_gain); !e.empty()) return e;
  }
  if (std::string e = validation_error(p.limits); !e.empty()) return e;
  return validation_error(p.convergence);
}

}  // namespace agarre::control
