// sim.gripper: the parallel-jaw gripper's actuator (docs/sim.md "Gripper"): open, close with a
// force limit, or move to a width. A command holds until another one comes.
//
//   command  ---> +---------------+--> width_m  double [m], between the inner faces of the fingers
//   width_m  ---> |  sim.gripper  |--> status   string
//   force_n  ---> +---------------+
#include "sim_component.hpp"

namespace agarre::sim {

class Gripper final : public SimComponent {
 public:
  Gripper() {
    declare_parameter("force_n", force_n_, 6.0, "Force limit of the finger motors when no force_n input is given")
        .range(0.01, 200.0)
        .units("N");
  }

  void step(const StepContext& ctx) override {
    SimWorld* w = sync(ctx);
    if (!w) return;
    const double force = force_in_.get() ? *force_in_.get() : force_n_;
    std::string status;
    if (const std::string* command = command_.get()) {
      if (*command != last_command_ || force != last_force_ || (width_in_.get() && *width_in_.get() != last_width_)) {
        if (*command == "open") {
          w->open_gripper(force);
        } else if (*command == "close") {
          w->close_gripper(force);
        } else if (*command == "width") {
          if (!width_in_.get()) status = "bad_command: 'width' needs the width_m input";
          else w->move_gripper_to(*width_in_.get(), force);
        } else if (*command != "hold") {
          status = "bad_command: '" + *command + "' is not open, close, width or hold";
        }
        last_command_ = *command;
        last_width_ = width_in_.get() ? *width_in_.get() : -1.0;
        last_force_ = force;
      }
    }
    const GripperState g = w->gripper_state();
    width_.write() = g.width_m;
    if (status.empty()) {
      status = last_command_.empty() ? "idle" : last_command_;
      if (g.object_between >= 0) status += ": holding '" + w->object_info(g.object_between).name + "'";
    }
    status_.write() = status;
  }

 private:
  Input<std::string>& command_ = declare_input<std::string>(
      "command", "open, close (with the force limit), width (to the width_m input) or hold; absent: keep the last one",
      Presence::optional);
  Input<double>& width_in_ =
      declare_input<double>("width_m", "Target opening for the 'width' command [m]", Presence::optional);
  Input<double>& force_in_ =
      declare_input<double>("force_n", "Force limit of the finger motors [N]; absent: the force_n parameter", Presence::optional);
  Output<double>& width_ = declare_output<double>("width_m", "Opening between the inner faces of the fingers [m]");
  Output<std::string>& status_ =
      declare_output<std::string>("status", "idle, open, close, width, hold or bad_command, and whether an object is held");

  double force_n_ = 6.0;
  std::string last_command_;
  double last_width_ = -1.0;
  double last_force_ = -1.0;
};

}  // namespace agarre::sim

AGARRE_COMPONENT(agarre::sim::Gripper, "sim.gripper",
                 "The simulated parallel-jaw gripper: open, close with a force limit, or move to a width.")
