// The status signals of the control law computed from its error over time: converged (the
// error stays below a threshold for some cycles) and diverging (it keeps growing), which a
// sequencer turns into events (DESIGN.md, "converged", §6.3.1: "the use of this control law
// should stop as soon as one of the restrictions fails").
#pragma once

#include <string>

namespace agarre::control {

struct ConvergenceCriteria {
  double converged_error_px = 0.5;  // largest distance of a point to its target, both images
  int converged_cycles = 5;         // consecutive cycles below it
  int diverging_cycles = 10;        // consecutive cycles of growth...
  double diverging_min_growth = 1e-3;  // ...each by more than this fraction of the error
};

// Empty when usable: threshold finite and > 0, cycle counts >= 1, growth finite and >= 0.
std::string validation_error(const ConvergenceCriteria& criteria);

enum class ErrorTrend { approaching, converged, diverging };
const char* to_string(ErrorTrend trend);

class ServoMonitor final {
 public:
  explicit ServoMonitor(ConvergenceCriteria criteria = {});
  // One cycle's error (the largest point-to-target distance, pixels).
  ErrorTrend update(double error_px);
  void reset();
  int cycles_below_threshold() const { return below_; }
  int cycles_growing() const { return growing_; }

 private:
  ConvergenceCriteria criteria_;
  double last_error_px_ = -1.0;  // < 0: no previous cycle
  int below_ = 0;
  int growing_ = 0;
};

}  // namespace agarre::control
