// The `shaping` package: command-shaping filters for scalar signals.
#include "agarre/plugin.hpp"

AGARRE_PLUGIN("shaping", "1.0.0")
