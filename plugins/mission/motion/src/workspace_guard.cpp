#include "agarre/mission/workspace_guard.hpp"

#include <algorithm>

namespace agarre::mission {

GuardResult guard_workspace(const Screw& command, const Eigen::Isometry3d& pose, const Workspace& box, bool table_contact,
                            double period_s, double finger_force_n) {
  GuardResult out;
  out.command = command;
  const Eigen::Matrix3d& r = pose.linear();
  Eigen::Vector3d v_world = r * command.head<3>();
  const Eigen::Vector3d p = pose.translation();
  static constexpr const char* kAxis[] = {"x", "y", "z"};
  for (int i = 0; i < 3; ++i) {
    const bool below = p[i] < box.min_m[i], above = p[i] > box.max_m[i];
    if (p[i] < box.min_m[i] - box.outside_tolerance_m || p[i] > box.max_m[i] + box.outside_tolerance_m) {
      // Said even when the command is not clipped (it moves back in): the stop must name why.
      out.outside = true;
      out.reason += std::string(out.reason.empty() ? "" : "; ") + "tcp " + kAxis[i] + " = " + std::to_string(p[i]) +
                    " m is outside [" + std::to_string(box.min_m[i]) + ", " + std::to_string(box.max_m[i]) + "] m by more than " +
                    std::to_string(box.outside_tolerance_m) + " m";
    }
    // Moving back in is allowed; moving further out is not, nor, inside, past a face within a period.
    double allowed = v_world[i];
    if (below) allowed = std::max(allowed, 0.0);
    else if (above) allowed = std::min(allowed, 0.0);
    else if (period_s > 0.0)
      allowed = std::clamp(allowed, (box.min_m[i] - p[i]) / period_s, (box.max_m[i] - p[i]) / period_s);
    if (allowed != v_world[i]) {
      const bool towards_min = v_world[i] < 0.0;
      v_world[i] = allowed;
      out.clipped = true;
      out.reason += std::string(out.reason.empty() ? "" : "; ") + "tcp " + kAxis[i] + " = " + std::to_string(p[i]) +
                    " m is " + (below ? "below " : above ? "above " : "nearing ") +
                    std::to_string(towards_min ? box.min_m[i] : box.max_m[i]) + " m";
    }
  }
  if (table_contact && v_world.z() < 0.0) {
    v_world.z() = 0.0;
    out.clipped = true;
    out.reason += std::string(out.reason.empty() ? "" : "; ") + "a finger touches the table";
  }
  if (box.max_finger_force_n > 0.0 && finger_force_n > box.max_finger_force_n && v_world.z() < 0.0) {
    v_world.z() = 0.0;
    out.clipped = true;
    out.reason += std::string(out.reason.empty() ? "" : "; ") + "a finger presses " + std::to_string(finger_force_n) +
                  " N, more than " + std::to_string(box.max_finger_force_n) + " N";
  }
  out.command.head<3>() = r.transpose() * v_world;
  return out;
}

}  // namespace agarre::mission
