#include "agarre/sequencing/arbitration.hpp"

#include <cmath>

namespace agarre::sequencing {

std::optional<std::string> check(const ArbitrationSettings& s, int inputs) {
  std::vector<bool> seen(static_cast<std::size_t>(inputs), false);
  for (int k : s.order) {
    if (k < 0 || k >= inputs) return "order names input " + std::to_string(k) + ", valid are 0 to " + std::to_string(inputs - 1);
    if (seen[static_cast<std::size_t>(k)]) return "order names input " + std::to_string(k) + " twice";
    seen[static_cast<std::size_t>(k)] = true;
  }
  if (s.policy == ArbitrationPolicy::weighted_sum && static_cast<int>(s.weights.size()) != inputs)
    return "weights has " + std::to_string(s.weights.size()) + " values, expected one per input (" + std::to_string(inputs) + ")";
  return std::nullopt;
}

ArbitrationResult arbitrate(const ArbitrationSettings& s, const std::vector<CommandInput>& inputs) {
  // All present commands must agree in size: a 4-d.o.f. and a 6-d.o.f. screw do not add up.
  std::size_t size = 0;
  int first = -1;
  for (std::size_t k = 0; k < inputs.size(); ++k) {
    const auto* c = inputs[k].command;
    if (!c) continue;
    if (first < 0) {
      first = static_cast<int>(k);
      size = c->size();
    } else if (c->size() != size) {
      return "input " + std::to_string(k) + " has " + std::to_string(c->size()) + " values, input " + std::to_string(first) +
             " has " + std::to_string(size);
    }
  }
  if (first < 0) return std::optional<Arbitrated>{};
  const auto value = [&](std::size_t k, std::size_t i) { return inputs[k].inhibited ? 0.0 : (*inputs[k].command)[i]; };
  Arbitrated out;
  out.command.assign(size, 0.0);
  if (s.policy == ArbitrationPolicy::priority) {
    for (int k : s.order) {
      const auto u = static_cast<std::size_t>(k);
      if (u >= inputs.size() || !inputs[u].command) continue;
      for (std::size_t i = 0; i < size; ++i) out.command[i] = value(u, i);
      out.winners.push_back(k);
      return std::optional<Arbitrated>{std::move(out)};
    }
    return std::optional<Arbitrated>{};  // the present inputs are not in the order: suppressed
  }
  double weight_sum = 0.0;
  for (std::size_t k = 0; k < inputs.size(); ++k) {
    if (!inputs[k].command) continue;
    const double w = s.policy == ArbitrationPolicy::weighted_sum ? s.weights[k] : 1.0;
    weight_sum += w;
    for (std::size_t i = 0; i < size; ++i) out.command[i] += w * value(k, i);
    if (!inputs[k].inhibited) out.winners.push_back(static_cast<int>(k));
  }
  // Normalised weights make a weighted mean: one behavior alone passes unchanged.
  if (s.policy == ArbitrationPolicy::weighted_sum && s.normalize && std::abs(weight_sum) > 1e-12)
    for (double& v : out.command) v /= weight_sum;
  return std::optional<Arbitrated>{std::move(out)};
}

}  // namespace agarre::sequencing
