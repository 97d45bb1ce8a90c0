// The status signals of the control law computed from its error over time: converged (the
// error stays below a threshold for some cycles) and diverging (it keeps growing), which a
// sequencer turns into events (docs/design-decisions.md, "converged", §6.3.1: "the use of this control law
// should stop as soon as one of the restrictions fails").
#pragma once

#include <string>

namespace agarre::control {

struct ConvergenceCriteria {
  double converged_error_px = 0.5;  // largest distance of a point to its target, both images
  int converged_cycles = 5;         // consecutive cycles below it
  int diverging_cycles = 10;        // consecutive cycles of growth...
  double diverging_min_growth = 1e-3;  // ...each by more than this fraction of the error
  // Settled (converged as well): the error below settled_error_px and its best not improved by
  // settled_improvement_px for settled_cycles cycles. With a rough calibration the target in the
  // two images is not reachable exactly and the error stops at a floor above converged_error_px
  // (thesis §6.6); 0: off, only converged_error_px counts.
  double settled_error_px = 0.0;
  int settled_cycles = 50;
  double settled_improvement_px = 0.5;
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
  // Whether the last converged came from the settled criterion (not from converged_error_px).
  bool settled() const { return settled_; }
  int cycles_without_improvement() const { return stalled_; }

 private:
  ConvergenceCriteria criteria_;
  double last_error_px_ = -1.0;  // < 0: no previous cycle
  int below_ = 0;
  int growing_ = 0;
  double best_error_px_ = -1.0;  // < 0: none yet
  int stalled_ = 0;
  bool settled_ = false;
};

}  // namespace agarre::control
