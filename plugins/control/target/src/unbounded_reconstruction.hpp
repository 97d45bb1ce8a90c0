// Eqs. 4.6-4.8 for a correspondence that may lie off the images. vision::reconstruct refuses
// such pixels, rightly for measured points; the corners of a grasp-aligned box are estimated,
// and may stick out of the image while the object does not.
#pragma once

#include <optional>

#include <Eigen/Core>

#include "agarre/vision/pixel.hpp"
#include "agarre/vision/stereo_head.hpp"

namespace agarre::control {

// nullopt for non-finite pixels or a disparity <= 0 (reconstruction.hpp says why).
std::optional<Eigen::Vector3d> reconstruct_unbounded(const vision::StereoHead& head, const vision::Pixel& left,
                                                     const vision::Pixel& right, vision::CameraSide frame);

}  // namespace agarre::control
