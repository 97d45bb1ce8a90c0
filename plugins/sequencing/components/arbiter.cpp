// sequencing.arbiter: combines the velocity commands of concurrent behaviors into the one the
// arm gets, by an explicit policy (docs/design-decisions.md, "Sequencing and concurrency"; thesis §7.3).
//
//              +---------------- sequencing.arbiter ----------------+
//   in0..in3 ->|  [optional] a behavior's command; absent: silent   |--> out     combined command
//   inhibit0..3|  [optional] true: that command counts as zeros     |--> winner  "in1", "in0+in2"
//              +-----------------------------------------------------+
#include <array>

#include "agarre/plugin.hpp"
#include "agarre/sequencing/arbitration.hpp"

namespace agarre::sequencing {
namespace {

constexpr int kInputs = 4;

class Arbiter final : public Component {
 public:
  Arbiter() {
    for (int k = 0; k < kInputs; ++k) {
      const auto n = std::to_string(k);
      commands_[k] = &declare_input<std::vector<double>>("in" + n, "Command of behavior " + n + " (absent: silent)", Presence::optional);
      inhibits_[k] = &declare_input<bool>("inhibit" + n, "While true, in" + n + " counts as a zero command", Presence::optional);
    }
    declare_parameter("policy", policy_, std::string("priority"),
                      "priority: the first present input in 'order' wins; inhibit: sum of the inputs, each zeroed while "
                      "inhibited; weighted_sum: sum of weight * input")
        .one_of({"priority", "inhibit", "weighted_sum"});
    declare_parameter("order", order_, std::vector<double>{0, 1, 2, 3},
                      "priority: input numbers, highest priority first; inputs not listed never win")
        .range(0, kInputs - 1);
    declare_parameter("weights", weights_, std::vector<double>{1, 1, 1, 1}, "weighted_sum: one weight per input")
        .range(-1e6, 1e6);
    declare_parameter("normalize", normalize_, true,
                      "weighted_sum: divide by the sum of the present inputs' weights (a weighted mean)");
  }

  Status configure() override {
    settings_.policy = policy_ == "inhibit"        ? ArbitrationPolicy::inhibit
                       : policy_ == "weighted_sum" ? ArbitrationPolicy::weighted_sum
                                                   : ArbitrationPolicy::priority;
    settings_.order.clear();
    for (double k : order_) {
      if (k != static_cast<int>(k)) return Status::refuse("order: " + std::to_string(k) + " is not an input number (0 to 3)");
      settings_.order.push_back(static_cast<int>(k));
    }
    settings_.weights = weights_;
    settings_.normalize = normalize_;
    if (auto why = check(settings_, kInputs)) return Status::refuse(*why);
    return Status::success();
  }

  void step(const StepContext&) override {
    std::vector<CommandInput> in(kInputs);
    for (int k = 0; k < kInputs; ++k) {
      in[k].command = commands_[k]->get();
      const bool* inhibit = inhibits_[k]->get();
      in[k].inhibited = inhibit && *inhibit;
    }
    auto result = arbitrate(settings_, in);
    if (auto* error = std::get_if<std::string>(&result)) throw std::runtime_error(*error);  // a step failure, reported
    auto& combined = std::get<0>(result);
    if (!combined) return;  // every behavior silent: so is the arbiter
    out_.set(combined->command);
    std::string names;
    for (int k : combined->winners) names += (names.empty() ? "in" : "+in") + std::to_string(k);
    winner_.set(names.empty() ? "none" : names);
  }

 private:
  std::array<Input<std::vector<double>>*, kInputs> commands_{};
  std::array<Input<bool>*, kInputs> inhibits_{};
  Output<std::vector<double>>& out_ = declare_output<std::vector<double>>("out", "The combined command");
  Output<std::string>& winner_ = declare_output<std::string>(
      "winner", "The inputs the command comes from: 'in1'; 'in0+in2' for the sums; 'none' when all are inhibited");
  std::string policy_;
  std::vector<double> order_;
  std::vector<double> weights_;
  bool normalize_ = true;
  ArbitrationSettings settings_;
};

}  // namespace
}  // namespace agarre::sequencing

AGARRE_COMPONENT(agarre::sequencing::Arbiter, "sequencing.arbiter",
                 "Combines up to four behaviors' commands by priority, inhibition or weighted sum.")
