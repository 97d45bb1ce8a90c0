#include "agarre/control/adaptive_gain.hpp"

#include <cmath>
#include <sstream>

namespace agarre::control {

double AdaptiveGain::at(double x) const {
  const double a = gain_at_zero - gain_at_infinity;
  if (a <= 0.0) return gain_at_infinity;  // a constant gain
  return a * std::exp(-(slope_at_zero / a) * x) + gain_at_infinity;
}

std::string validation_error(const AdaptiveGain& g) {
  std::ostringstream out;
  if (!(std::isfinite(g.gain_at_infinity) && g.gain_at_infinity > 0.0)) {
    out << "adaptive gain: gain_at_infinity must be positive and finite, got " << g.gain_at_infinity;
  } else if (!(std::isfinite(g.gain_at_zero) && g.gain_at_zero >= g.gain_at_infinity)) {
    out << "adaptive gain: gain_at_zero must be finite and at least gain_at_infinity (" << g.gain_at_infinity
        << "), got " << g.gain_at_zero;
  } else if (g.gain_at_zero > g.gain_at_infinity && !(std::isfinite(g.slope_at_zero) && g.slope_at_zero > 0.0)) {
    out << "adaptive gain: slope_at_zero must be positive and finite, got " << g.slope_at_zero;
  }
  return out.str();
}

}  // namespace agarre::control
