// The vision package: image sensors, primary perception (thesis §4.2) and data viewers (§6.6).
#include "agarre/plugin.hpp"

AGARRE_PLUGIN("vision", "1.0.0")
