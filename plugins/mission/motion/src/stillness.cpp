#include "agarre/mission/stillness.hpp"

namespace agarre::mission {

double StillnessClock::update(const Eigen::Vector3d& position, bool at_goal, double time_s, double period_s) {
  const bool moving = !last_position_ || (position - *last_position_).norm() > still_m_s_ * period_s;
  last_position_ = position;
  if (!at_goal || moving) {
    still_since_s_.reset();
    return 0.0;
  }
  if (!still_since_s_) still_since_s_ = time_s;
  return time_s - *still_since_s_;
}

}  // namespace agarre::mission
