// The tracking package: grasp tracking along a sequence (thesis §5.4, algorithm 5.2), the
// external grasp tracking between the two images of a stereo pair, and the B-spline tracker.
#include "agarre/plugin.hpp"

AGARRE_PLUGIN("tracking", "1.0.0")
