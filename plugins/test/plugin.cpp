// The test package: components for testing tasks and plugins (fault injection). It ships with
// the SDK so that a user's own tasks can be tested for faults by XML alone.
#include "agarre/plugin.hpp"

AGARRE_PLUGIN("test", "1.0.0")
