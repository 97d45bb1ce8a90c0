#include "starvation.hpp"

#include <map>
#include <set>

#include "agarre/host/task_node.hpp"

namespace agarre {
namespace {

struct Producer {
  std::size_t node;
  const OutputBase* output;
};

// The first required, connected input of `node` without a value; null when none.
const InputBase* first_absent_input(const TaskNode& node) {
  for (const auto& in : node.component->inputs())
    if (in->required() && in->connected() && !in->present()) return in.get();
  return nullptr;
}

}  // namespace

std::string describe_starvation(const std::vector<TaskNode>& nodes, const std::vector<char>& active) {
  std::map<const SlotBase*, Producer> producer_of;
  for (std::size_t i = 0; i < nodes.size(); ++i)
    for (const auto& out : nodes[i].component->outputs())
      if (const SlotBase* slot = out->slot()) producer_of[slot] = {i, out.get()};

  // Each starving node walks up its chain of absent inputs to the output that is absent although
  // what it needs is there (or that needs nothing): that output is where the values stop.
  std::map<std::pair<std::size_t, const OutputBase*>, std::vector<std::string>> heads;
  for (std::size_t i = 0; i < nodes.size(); ++i) {
    if (!active[i]) continue;
    const InputBase* absent = first_absent_input(nodes[i]);
    if (!absent) continue;
    std::set<std::size_t> seen{i};
    auto found = producer_of.find(absent->source());
    while (found != producer_of.end()) {
      const InputBase* further = first_absent_input(nodes[found->second.node]);
      if (!further || !seen.insert(found->second.node).second) break;
      const auto next = producer_of.find(further->source());
      if (next == producer_of.end()) break;
      found = next;
    }
    if (found == producer_of.end()) continue;
    auto& needers = heads[{found->second.node, found->second.output}];
    if (needers.size() < 2) needers.push_back(nodes[i].path);
  }
  std::string text;
  for (const auto& [head, needers] : heads) {
    if (!text.empty()) text += "; ";
    text += "nothing from '" + nodes[head.first].path + "." + head.second->name() + "' this cycle (needed by '" + needers.front() + "'";
    if (needers.size() > 1) text += " and others";
    text += ")";
  }
  return text;
}

}  // namespace agarre
