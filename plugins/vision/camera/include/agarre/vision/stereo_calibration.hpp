// Everything the grasp-execution task knows about its cameras (thesis §4.1): the model of the
// stereo head and, for a head on the arm, the model of camera configuration of each camera.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "agarre/vision/camera_configuration.hpp"
#include "agarre/vision/stereo_head.hpp"

namespace agarre::vision {

struct StereoCalibration {
  std::string name;  // free text from the file, e.g. "simulated stereo head"
  StereoHead head;
  // ^lT_e and ^rT_e (§4.1.2); both or neither (a head not mounted on an arm has none).
  std::optional<CameraConfiguration> left_configuration;
  std::optional<CameraConfiguration> right_configuration;

  bool has_configuration() const { return left_configuration && right_configuration; }
  const std::optional<CameraConfiguration>& configuration(CameraSide side) const {
    return side == CameraSide::left ? left_configuration : right_configuration;
  }
  // ^rT_l implied by the two configurations: ^rT_e (^lT_e)^-1. Requires has_configuration().
  RigidTransform right_from_left_via_end_effector() const;
};

}  // namespace agarre::vision
