// The safety guard of the mission (issue 8, thesis §7.3 "concurrent behaviors"): a command that
// would take the tool out of its workspace box, push a finger into the table, or push down while
// a finger presses harder than the arm may (issue 24), loses the offending part. Plain C++ and
// Eigen, no framework.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <string>

#include "agarre/mission/tcp_motion.hpp"

namespace agarre::mission {

struct Workspace {
  Eigen::Vector3d min_m{0.25, -0.30, 0.002};  // world frame; min z: the tcp above the table
  Eigen::Vector3d max_m{0.75, 0.30, 0.45};
  // The tcp counts as outside (GuardResult::outside) only beyond the box by more than this: the
  // arm follows a clipped command with a lag of a fraction of a millimetre.
  double outside_tolerance_m = 0.0;
  // While a finger presses harder than this, no motion down (world -Z); 0: no bound.
  double max_finger_force_n = 0.0;
};

struct GuardResult {
  Screw command = Screw::Zero();  // in e, what may be sent
  bool outside = false;           // the tcp is outside the box
  bool clipped = false;           // part of the command was removed
  std::string reason;             // which bound, which axis; empty when nothing was done
};

// `command`, `pose`: the screw in e and world_T_e. `table_contact`: a finger touches the table
// (downward motion removed). Rotations are never removed: they do not move the tcp. With a
// period_s > 0 the motion is also slowed so that one period of it ends on the box's face, not
// beyond it; 0: only motion from outside further out is removed. `finger_force_n`: the larger of
// the two fingers' forces, against box.max_finger_force_n.
GuardResult guard_workspace(const Screw& command, const Eigen::Isometry3d& pose, const Workspace& box, bool table_contact,
                            double period_s = 0.0, double finger_force_n = 0.0);

}  // namespace agarre::mission
