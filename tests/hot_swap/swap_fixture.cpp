// Hot-swap fixture: one source, built in several variants (SWAP_FIXTURE_VARIANT) that all land
// in files named swap_fixture.so, each in a folder of its own, so that a test can put one
// variant over another on a search-path folder as a rebuild would.
//   1, 2  good builds: swapfix.constant writes 1.0 or 2.0 (times `scale`), same interface
//   3     broken rebuild: swapfix.constant is gone (only swapfix.other is left)
//   4     broken rebuild: swapfix.constant calls a function no library defines
//   5     broken rebuild: swapfix.constant's output changed type (int64)
// Every variant also declares swapfix.bounded_gain, with demo.gain's ports and a narrower
// parameter range (a parameter carried over by name that does not fit).
//
//          +--------------------+
//          |  swapfix.constant  |--> value
//          +--------------------+
#include <cstdint>

#include "agarre/plugin.hpp"

#ifndef SWAP_FIXTURE_VARIANT
#error "build with SWAP_FIXTURE_VARIANT=1..5"
#endif

namespace swapfix {

#if SWAP_FIXTURE_VARIANT == 4
double calibrate(double raw);  // declared, defined nowhere: the library does not load
#endif

#if SWAP_FIXTURE_VARIANT == 5
using Value = std::int64_t;
#else
using Value = double;
#endif

class Constant final : public agarre::Component {
 public:
  Constant() { declare_parameter("scale", scale_, 1.0, "Multiplier of the build's constant").range(0.0, 100.0); }
  void step(const agarre::StepContext&) override {
#if SWAP_FIXTURE_VARIANT == 4
    value_.set(calibrate(scale_));
#else
    value_.set(static_cast<Value>(SWAP_FIXTURE_VARIANT * scale_));
#endif
  }

 private:
  agarre::Output<Value>& value_ = declare_output<Value>("value", "The build's constant (variant number) times scale");
  double scale_;
};

//           +------------------------+
//   in ---->|  swapfix.bounded_gain  |--> out
//           +------------------------+
class BoundedGain final : public agarre::Component {
 public:
  BoundedGain() {
    declare_parameter("gain", gain_, 1.0, "Multiplier (narrower than demo.gain's)").range(0.0, 10.0);
    declare_parameter("alpha", alpha_, 0.5, "Not used: only there to be carried over").range(0.0, 1.0);
  }
  void step(const agarre::StepContext&) override {
    if (const double* v = in_.get()) out_.set(gain_ * *v);
  }

 private:
  agarre::Input<double>& in_ = declare_input<double>("in", "Value to scale");
  agarre::Output<double>& out_ = declare_output<double>("out", "gain * in");
  double gain_, alpha_;
};

}  // namespace swapfix

#if SWAP_FIXTURE_VARIANT == 3
AGARRE_COMPONENT(swapfix::Constant, "swapfix.other", "The type the broken rebuild renamed.")
#else
AGARRE_COMPONENT(swapfix::Constant, "swapfix.constant", "Writes the build's constant.")
#endif
AGARRE_COMPONENT(swapfix::BoundedGain, "swapfix.bounded_gain", "demo.gain with a gain between 0 and 10.")
#define SWAPFIX_TEXT2(x) #x
#define SWAPFIX_TEXT(x) SWAPFIX_TEXT2(x)
AGARRE_PLUGIN("swapfix", "1.0." SWAPFIX_TEXT(SWAP_FIXTURE_VARIANT))
