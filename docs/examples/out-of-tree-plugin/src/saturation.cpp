// Saturation of a scalar command to [lower, upper], e.g. a joint velocity limit, with a
// flag that says when the limit is active.
#include <algorithm>

#include "agarre/plugin.hpp"

namespace shaping {

//           +--------------+
//   in ---->|  saturation  |--> out
//           |              |--> saturated
//           +--------------+
class Saturation final : public agarre::Component {
 public:
  Saturation() {
    declare_parameter("lower", lower_, -1.0, "Smallest value let through");
    declare_parameter("upper", upper_, 1.0, "Largest value let through");
  }
  agarre::Status configure() override {
    if (lower_ > upper_)
      return agarre::Status::refuse("lower (" + agarre::format_value(lower_) + ") must not exceed upper (" +
                                    agarre::format_value(upper_) + ")");
    return agarre::Status::success();
  }
  void step(const agarre::StepContext&) override {
    const double* v = in_.get();
    if (!v) return;
    const double limited = std::clamp(*v, lower_, upper_);
    out_.set(limited);
    saturated_.set(limited != *v);
  }

 private:
  agarre::Input<double>& in_ = declare_input<double>("in", "Value to limit");
  agarre::Output<double>& out_ = declare_output<double>("out", "in clamped to [lower, upper]");
  agarre::Output<bool>& saturated_ = declare_output<bool>("saturated", "True while the limit is active");
  double lower_, upper_;
};

}  // namespace shaping

AGARRE_COMPONENT(shaping::Saturation, "shaping.saturation", "Clamps a value to [lower, upper].")
