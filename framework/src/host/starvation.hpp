// What the stepping nodes are waiting for: the values that are absent this cycle at the head of
// each chain of absences. A state that ends on its timeout because a camera (or a spliced
// fault) gives nothing then names the silent output, not only the state (docs/reliability.md).
#pragma once

#include <string>
#include <vector>

namespace agarre {

struct TaskNode;

// "nothing from 'head.left' this cycle (needed by 'left_perception/smooth')", several joined
// by "; "; empty when every required input of the active nodes has its value.
std::string describe_starvation(const std::vector<TaskNode>& nodes, const std::vector<char>& active);

}  // namespace agarre
