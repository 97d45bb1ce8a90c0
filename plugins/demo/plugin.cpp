// The demo package: scalar and image components used by the demo task, tests and benchmarks.
#include "agarre/plugin.hpp"

AGARRE_PLUGIN("demo", "1.0.0")
