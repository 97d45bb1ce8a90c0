// Combining the commands of concurrent behaviors into one (docs/design-decisions.md, "Sequencing and
// concurrency"; thesis §7.3): priority / suppression and inhibition as in subsumption, and the
// weighted sum of motor schemas. Plain C++, no framework dependency.
#pragma once

#include <optional>
#include <string>
#include <variant>
#include <vector>

namespace agarre::sequencing {

enum class ArbitrationPolicy {
  priority,      // the first present command in `order` wins and suppresses the others
  inhibit,       // the sum of the present commands (each zeroed while inhibited)
  weighted_sum,  // sum of weight * command over present commands, optionally / sum of their weights
};

struct ArbitrationSettings {
  ArbitrationPolicy policy = ArbitrationPolicy::priority;
  std::vector<int> order;       // priority: input indices, highest priority first
  std::vector<double> weights;  // weighted_sum: one per input
  bool normalize = true;        // weighted_sum: divide by the sum of the present inputs' weights
};

// One input of a cycle: the command (null when the behavior is silent) and its inhibition.
struct CommandInput {
  const std::vector<double>* command = nullptr;
  bool inhibited = false;  // the command counts as zeros of its size
};

struct Arbitrated {
  std::vector<double> command;
  std::vector<int> winners;  // the inputs the command comes from (one for priority)
};

// Checks settings for `inputs` inputs; the reason when they are inconsistent.
std::optional<std::string> check(const ArbitrationSettings& s, int inputs);

// The combined command; nothing (std::nullopt in the variant's first alternative) when every
// input is silent, or an error text when the present commands differ in size.
using ArbitrationResult = std::variant<std::optional<Arbitrated>, std::string>;
ArbitrationResult arbitrate(const ArbitrationSettings& s, const std::vector<CommandInput>& inputs);

}  // namespace agarre::sequencing
