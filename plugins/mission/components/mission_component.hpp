// What the mission's components share (issue 8): knowing when a visit of their state begins, and
// reading the tool pose. A sequencer steps a node only while one of its states is active
// (docs/task-xml.md "sequencer"), so a step that does not follow the previous one directly is the
// first of a new visit: the component starts its motion again from where the tool is.
#pragma once

#include <cmath>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "agarre/mission/tcp_motion.hpp"
#include "agarre/plugin.hpp"

namespace agarre::mission {

class VisitTracker {
 public:
  // True on the first step of a visit.
  bool begin(std::uint64_t cycle) {
    const bool fresh = !last_ || cycle != *last_ + 1;
    last_ = cycle;
    return fresh;
  }
  void reset() { last_.reset(); }

 private:
  std::optional<std::uint64_t> last_;
};

inline std::string millimetres(double metres) { return std::to_string(static_cast<long>(std::lround(metres * 1e3))) + " mm"; }

}  // namespace agarre::mission
