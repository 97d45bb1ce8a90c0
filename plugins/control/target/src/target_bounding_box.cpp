#include "agarre/control/target_bounding_box.hpp"

namespace agarre::control {

std::array<Eigen::Vector3d, 4> target_bounding_box(const LandmarkSegment& landmark, const TargetBoxParams& params) {
  std::array<Eigen::Vector3d, 4> box;
  box[0] = landmark.centre_m + params.side * params.w1_m * landmark.direction;  // P_bb1*, eq. 6.12
  box[3] = landmark.centre_m - params.side * params.w2_m * landmark.direction;  // P_bb4*, eq. 6.13
  box[1] = box[0] + params.h_m * landmark.normal;                               // P_bb2*, eq. 6.14
  box[2] = box[3] + params.h_m * landmark.normal;                               // P_bb3*, eq. 6.15
  return box;
}

}  // namespace agarre::control
