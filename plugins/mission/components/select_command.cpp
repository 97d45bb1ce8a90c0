// mission.select_command: the gripper's one command input fed by the behaviors of several states
// (final close, reopen, retreat, safe stop): the first present of in0..in3. The sequencer steps
// one of them at a time, so at most one is normally present; the order settles overlaps.
//
//   in0..in3 --->+------------------------+--> out     the first present command
//                | mission.select_command |--> source  "in2", or absent with out
//                +------------------------+
#include <array>

#include "agarre/plugin.hpp"

namespace agarre::mission {
namespace {

class SelectCommand final : public Component {
 public:
  SelectCommand() {
    for (std::size_t k = 0; k < in_.size(); ++k)
      in_[k] = &declare_input<std::string>("in" + std::to_string(k), "A command (absent: silent)", Presence::optional);
  }

  void step(const StepContext&) override {
    for (std::size_t k = 0; k < in_.size(); ++k) {
      if (const std::string* c = in_[k]->get()) {
        out_.write() = *c;
        source_.write() = "in" + std::to_string(k);
        return;
      }
    }
  }

 private:
  std::array<Input<std::string>*, 4> in_{};
  Output<std::string>& out_ = declare_output<std::string>("out", "The first present input; absent when all are");
  Output<std::string>& source_ = declare_output<std::string>("source", "Which input it came from");
};

}  // namespace
}  // namespace agarre::mission

AGARRE_COMPONENT(agarre::mission::SelectCommand, "mission.select_command",
                 "The first present of four string commands (the gripper's command from the behavior of the state).")
