// The sequencing package (thesis §7.3): the grasp-mission sequencer and the arbiter that
// combines concurrent behaviors' commands.
#include "agarre/plugin.hpp"

AGARRE_PLUGIN("sequencing", "1.0.0")
