// The core package: components every task may use (record and replay).
#include "agarre/plugin.hpp"

AGARRE_PLUGIN("core", "1.0.0")
