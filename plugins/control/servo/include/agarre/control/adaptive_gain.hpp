// An optional adaptive gain for the proportional law of eq. 6.34 (not in the thesis, which
// uses a constant λ): the law of ViSP's vpAdaptiveGain,
//   λ(x) = a · exp(-b · x) + c,  a = λ(0) - λ(∞),  b = λ'(0) / a,  c = λ(∞),
// with x = ||e||∞ of the task function e = L_s^† (s̄ - s*) (eq. 6.32), as vpServo evaluates it.
// It is large near the target (fast final convergence) and small far from it (no velocity peak
// at the start).
#pragma once

#include <string>

namespace agarre::control {

struct AdaptiveGain {
  double gain_at_zero = 4.0;      // λ(0), 1/s
  double gain_at_infinity = 0.4;  // λ(∞), 1/s
  double slope_at_zero = 30.0;    // λ'(0) = dλ/dx at x = 0, 1/s per normalised unit

  // λ(x); x >= 0.
  double at(double error_inf_norm) const;
};

// Empty when usable: λ(0) >= λ(∞) > 0, λ'(0) > 0 when λ(0) > λ(∞), all finite.
std::string validation_error(const AdaptiveGain& gain);

}  // namespace agarre::control
