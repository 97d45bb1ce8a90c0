// The control package: the target generator of the grasp execution (thesis §6.4) and the
// visual-servoing control law (§6.3.2, §6.5).
#include "agarre/plugin.hpp"

AGARRE_PLUGIN("control", "1.0.0")
