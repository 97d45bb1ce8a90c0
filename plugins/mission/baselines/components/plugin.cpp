// The baseline package (issue 8, the grasp campaign): baseline grasps fed the same images as the
// thesis's grasp search, behind the same grasp port (agarre::grasp_baselines, ../src).
#include "agarre/plugin.hpp"

AGARRE_PLUGIN("baseline", "0.1.0")
