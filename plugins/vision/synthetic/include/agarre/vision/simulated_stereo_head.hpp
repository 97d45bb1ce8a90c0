// The stereo head of the simulated arm, built in code: the same values as
// plugins/vision/camera/data/sim_stereo_head.xml (640x480, f = 4 mm, 6 um pixels, baseline 6 cm).
#pragma once

#include "agarre/vision/stereo_head.hpp"

namespace agarre::vision {

StereoHead simulated_stereo_head();

}  // namespace agarre::vision
