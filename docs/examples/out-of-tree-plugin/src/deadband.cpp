// Deadband on a scalar command: values within `width` of `center` become `center`, so
// sensor noise or a joystick's rest jitter does not move the robot.
#include <cmath>

#include "agarre/plugin.hpp"

namespace shaping {

//           +------------+
//   in ---->|  deadband  |--> out
//           +------------+
// With `continuous` the band is subtracted outside it (no jump at the band's edge);
// without it values outside the band pass unchanged.
class Deadband final : public agarre::Component {
 public:
  Deadband() {
    declare_parameter("center", center_, 0.0, "Value the band is centred on");
    declare_parameter("width", width_, 0.05, "Half-width of the band around center").range(0.0, 1e6);
    declare_parameter("continuous", continuous_, true, "Subtract the band outside it so the output has no jump");
  }
  void step(const agarre::StepContext&) override {
    const double* v = in_.get();
    if (!v) return;  // absent in, absent out
    const double offset = *v - center_;
    if (std::abs(offset) <= width_)
      out_.set(center_);
    else
      out_.set(continuous_ ? *v - std::copysign(width_, offset) : *v);
  }

 private:
  agarre::Input<double>& in_ = declare_input<double>("in", "Raw value");
  agarre::Output<double>& out_ = declare_output<double>("out", "Value with the deadband applied");
  double center_, width_;
  bool continuous_;
};

}  // namespace shaping

AGARRE_COMPONENT(shaping::Deadband, "shaping.deadband", "Zeroes small deviations around a centre value.")
