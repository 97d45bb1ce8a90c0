// The final close's descent with the finger contact sensors (issue 24; thesis §7.3, contact
// sensing to finish the grasp): when the fingers coming down must stop (a finger landed on the
// object, or one presses harder than the arm may), and where the next try goes down. With the
// arm, a finger that landed on the object was pressed on it at 50-390 N until the state's timeout.
// Plain C++ and Eigen, no framework.
#pragma once

#include <Eigen/Core>
#include <string>

namespace agarre::mission {

// The contact sensors in one cycle (sim.finger_contacts' outputs).
struct FingerReading {
  double left_force_n = 0.0;   // the +X_e finger
  double right_force_n = 0.0;  // the -X_e finger
  bool table_contact = false;  // a finger touches the table
};

struct DescentLimits {
  double contact_force_n = 1.0;  // a finger pressing this hard touches something
  double max_force_n = 20.0;     // no finger may press harder, whatever it touches
};

enum class Descent {
  clear,   // nothing felt: go on down
  table,   // a finger on the table, lightly: the grasp height is where the table is
  landed,  // a finger on something that is not the table (the object), or pressing too hard: stop, back off
};

// Which fingers: bit 0 the left (+X_e) finger, bit 1 the right (-X_e) one.
inline constexpr int kLeftFinger = 1, kRightFinger = 2;

struct DescentCheck {
  Descent verdict = Descent::clear;
  int fingers = 0;       // the fingers that feel a contact
  double force_n = 0.0;  // the larger of the two forces
};

DescentCheck check_descent(const FingerReading& reading, const DescentLimits& limits);

// "the left finger", "the right finger", "both fingers".
std::string finger_names(int fingers);

// Where a try goes down: the tool's offset from the plan in its own frame (X_e across the grasp,
// along the closing direction; Y_e along the fingers' width) and the opening.
struct DescentTry {
  Eigen::Vector2d offset_e_m = Eigen::Vector2d::Zero();
  double opening_m = 0.0;
};

struct RealignParams {
  double widen_m = 0.003;         // each side, per try (one finger: the landed side only)
  double sideways_m = 0.010;      // along Y_e, off a part of the object beside the grasp line: half a finger's width
  double max_opening_m = 0.10;    // the gripper's largest opening
};

// The try after `landing` (try `next_try` = 1, 2, ...; 0 is the plan) where `fingers` landed:
// every try opens wider than the one that landed: a single landed finger moves out by
// 2 x widen_m and the other stays where it was (the estimate was off across the grasp line),
// both move out by widen_m when both landed; from the second try on the tool is also shifted
// along Y_e by +sideways_m, -sideways_m, +2 sideways_m, -2 sideways_m ... from the plan: the
// fingers' 20 mm width lies on another part of the object beside the grasp line (the other arm
// of an L, a tree's branches, a C's curve), which no opening clears. The opening never exceeds
// max_opening_m (a single finger's move is cut accordingly).
DescentTry realign(const DescentTry& landing, int fingers, int next_try, const RealignParams& params);

}  // namespace agarre::mission
