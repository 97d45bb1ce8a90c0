// The grasp package: grasp search and evaluation on object contours (thesis §5.2) and its viewer.
#include "agarre/plugin.hpp"

AGARRE_PLUGIN("grasp", "1.0.0")
