// The mission package (issue 8; thesis §3.2, §6.3.1, §7.3): the behaviors of a grasp mission
// around the visual approach (pre-position, final close, lift and verify, the recovery motions),
// the concurrent safety guard, and the small helpers the mission task needs (a command selector,
// a CSV log). The motions are in the library agarre::mission_motion (motion/).
#include "agarre/plugin.hpp"

AGARRE_PLUGIN("mission", "0.1.0")
