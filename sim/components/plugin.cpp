// The sim plugin (issue 7): components of the simulated world, its stereo head, arm, gripper,
// finger contacts and ground truth (docs/sim.md). Swapping them for real-hardware plugins is the
// only change a task needs.
#include "agarre/plugin.hpp"

AGARRE_PLUGIN("sim", "0.1.0")
