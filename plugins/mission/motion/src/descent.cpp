#include "agarre/mission/descent.hpp"

#include <algorithm>
#include <cmath>

namespace agarre::mission {

DescentCheck check_descent(const FingerReading& reading, const DescentLimits& limits) {
  DescentCheck check;
  if (reading.left_force_n >= limits.contact_force_n) check.fingers |= kLeftFinger;
  if (reading.right_force_n >= limits.contact_force_n) check.fingers |= kRightFinger;
  check.force_n = std::max(reading.left_force_n, reading.right_force_n);
  if (!check.fingers) return check;
  // A finger may touch the table lightly (the table is higher than planned): the close starts
  // there. Pressing too hard is never allowed, on the table or not.
  check.verdict = reading.table_contact && check.force_n <= limits.max_force_n ? Descent::table : Descent::landed;
  return check;
}

std::string finger_names(int fingers) {
  switch (fingers & (kLeftFinger | kRightFinger)) {
    case kLeftFinger: return "the left finger";
    case kRightFinger: return "the right finger";
    case kLeftFinger | kRightFinger: return "both fingers";
  }
  return "no finger";
}

DescentTry realign(const DescentTry& landing, int fingers, int next_try, const RealignParams& params) {
  DescentTry next = landing;
  const bool left = fingers & kLeftFinger, right = fingers & kRightFinger;
  const double room = std::max(params.max_opening_m - landing.opening_m, 0.0);
  if (left != right) {
    // One finger landed: it moves out, the other one stays (the tool shifts by half the growth).
    const double grow = std::min(2.0 * params.widen_m, room);
    next.opening_m += grow;
    next.offset_e_m.x() += (left ? 0.5 : -0.5) * grow;
  } else {
    next.opening_m += std::min(2.0 * params.widen_m, room);
  }
  if (next_try >= 2) {
    const int step = next_try / 2;  // 2, 3 -> 1; 4, 5 -> 2; ...
    next.offset_e_m.y() = (next_try % 2 == 0 ? 1.0 : -1.0) * step * params.sideways_m;
  }
  return next;
}

}  // namespace agarre::mission
