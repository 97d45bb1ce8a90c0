#include "agarre/vision/stereo_calibration.hpp"

namespace agarre::vision {

RigidTransform StereoCalibration::right_from_left_via_end_effector() const {
  return right_configuration->camera_from_end_effector() * left_configuration->end_effector_from_camera();
}

}  // namespace agarre::vision
