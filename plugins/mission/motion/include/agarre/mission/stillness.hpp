// How long a tool has been still at its goal, from its positions cycle by cycle: the lift's hold
// is verified only after a still spell, so a lift that overshoots and swings on a late or wrong
// pose (docs/reliability.md, the fault campaign) does not end "succeeded" with the arm moving.
// Plain C++ and Eigen, no framework.
#pragma once

#include <Eigen/Core>
#include <optional>

namespace agarre::mission {

class StillnessClock {
 public:
  explicit StillnessClock(double still_m_s) : still_m_s_(still_m_s) {}
  void reset() {
    still_since_s_.reset();
    last_position_.reset();
  }
  // Feeds one cycle: the tool's position, whether it is at its goal, the cycle's time and
  // period. Returns how long it has been still at the goal (0 while it moves faster than
  // still_m_s between two cycles, is away from the goal, or on its first reading).
  double update(const Eigen::Vector3d& position, bool at_goal, double time_s, double period_s);

 private:
  double still_m_s_;
  std::optional<double> still_since_s_;
  std::optional<Eigen::Vector3d> last_position_;
};

}  // namespace agarre::mission
