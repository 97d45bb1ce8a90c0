// seqtest.script: a test component that raises signals on given steps of its own, counts its
// steps, and writes a fixed command, so that the sequencer tests can drive every transition of a
// machine with fake signals and see which nodes stepped.
#include <sstream>
#include <stdexcept>

#include "agarre/plugin.hpp"

namespace {

class Script final : public agarre::Component {
 public:
  Script() {
    declare_parameter("raise", raise_, std::string(),
                      "Signals by step of this component (1-based): 'k:name' once at step k, '%k:name' every k steps, "
                      "'k:name:detail'; separated by spaces");
    declare_parameter("throw_at", throw_at_, std::int64_t{-1}, "Step (1-based) at which step() throws; -1: never").range(-1, 1e9);
    declare_parameter("command", command_, std::vector<double>{}, "Written on 'command' at every step; empty: not written");
    declare_parameter("inhibit", inhibit_, false, "Written on 'inhibit' at every step");
  }
  agarre::Status configure() override {
    rules_.clear();
    std::istringstream is(raise_);
    for (std::string item; is >> item;) {
      Rule r;
      r.every = item[0] == '%';
      const auto colon = item.find(':');
      if (colon == std::string::npos) return agarre::Status::refuse("raise: '" + item + "' is not 'k:name'");
      try {
        r.step = std::stoull(item.substr(r.every ? 1 : 0, colon - (r.every ? 1 : 0)));
      } catch (const std::exception&) {
        return agarre::Status::refuse("raise: '" + item + "' does not start with a step number");
      }
      const auto rest = item.substr(colon + 1);
      const auto colon2 = rest.find(':');
      r.name = rest.substr(0, colon2);
      if (colon2 != std::string::npos) r.detail = rest.substr(colon2 + 1);
      if (r.step == 0 || r.name.empty()) return agarre::Status::refuse("raise: '" + item + "' needs a step >= 1 and a name");
      rules_.push_back(r);
    }
    return agarre::Status::success();
  }
  agarre::Status start() override {
    steps_ = 0;
    return agarre::Status::success();
  }
  void step(const agarre::StepContext& ctx) override {
    ++steps_;
    out_.set(static_cast<double>(steps_));
    saw_.set(in_.present());
    if (!command_.empty()) command_out_.set(command_);
    inhibit_out_.set(inhibit_);
    for (const auto& r : rules_)
      if (r.every ? steps_ % r.step == 0 : steps_ == r.step) ctx.raise(r.name, r.detail);
    if (throw_at_ >= 0 && steps_ == static_cast<std::uint64_t>(throw_at_)) throw std::runtime_error("scripted failure");
  }

 private:
  struct Rule {
    std::uint64_t step = 0;
    bool every = false;
    std::string name;
    std::string detail;
  };
  agarre::Input<double>& in_ = declare_input<double>("in", "Any value; 'saw_input' says whether it was present", agarre::Presence::optional);
  agarre::Output<double>& out_ = declare_output<double>("out", "Number of steps so far");
  agarre::Output<bool>& saw_ = declare_output<bool>("saw_input", "Whether 'in' was present this step");
  agarre::Output<std::vector<double>>& command_out_ = declare_output<std::vector<double>>("command", "The 'command' parameter");
  agarre::Output<bool>& inhibit_out_ = declare_output<bool>("inhibit", "The 'inhibit' parameter");
  std::string raise_;
  std::int64_t throw_at_ = -1;
  std::vector<double> command_;
  bool inhibit_ = false;
  std::vector<Rule> rules_;
  std::uint64_t steps_ = 0;
};

}  // namespace

AGARRE_COMPONENT(Script, "seqtest.script", "Raises scripted signals and counts its steps (sequencer tests).")
AGARRE_PLUGIN("seqtest", "1.0.0")
