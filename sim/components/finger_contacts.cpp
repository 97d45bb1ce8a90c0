// sim.finger_contacts: the contact sensors of the two fingers (thesis §7.3, contact sensing to
// finish the grasp; docs/sim.md "Gripper").
//
//   +----------------------+--> left_force_n, right_force_n  double [N], normal force on each finger
//   | sim.finger_contacts  |--> holding                      bool, both inner faces press one object
//   |                      |--> touched                      string, the object held or touched ("" none)
//   +----------------------+--> table_contact                bool, a finger touches the table
#include "sim_component.hpp"

namespace agarre::sim {

class FingerContacts final : public SimComponent {
 public:
  void step(const StepContext& ctx) override {
    SimWorld* w = sync(ctx);
    if (!w) return;
    const GripperState g = w->gripper_state();
    left_force_.write() = g.fingers[0].normal_force_n;
    right_force_.write() = g.fingers[1].normal_force_n;
    holding_.write() = g.object_between >= 0;
    const int touched = g.object_between >= 0 ? g.object_between
                        : g.fingers[0].touched_object >= 0 ? g.fingers[0].touched_object
                                                           : g.fingers[1].touched_object;
    touched_.write() = touched >= 0 ? w->object_info(touched).name : std::string();
    table_.write() = g.fingers[0].touches_table || g.fingers[1].touches_table;
  }

 private:
  Output<double>& left_force_ = declare_output<double>("left_force_n", "Normal force on the left (+X_e) finger [N]");
  Output<double>& right_force_ = declare_output<double>("right_force_n", "Normal force on the right (-X_e) finger [N]");
  Output<bool>& holding_ =
      declare_output<bool>("holding", "Whether both fingers press the same object on their inner faces");
  Output<std::string>& touched_ =
      declare_output<std::string>("touched", "Name of the object held, or else touched by a finger; empty: none");
  Output<bool>& table_ = declare_output<bool>("table_contact", "Whether a finger touches the table");
};

}  // namespace agarre::sim

AGARRE_COMPONENT(agarre::sim::FingerContacts, "sim.finger_contacts",
                 "The contact sensors of the simulated fingers: forces, whether an object is held.")
