#include "agarre/control/target_grasp.hpp"

namespace agarre::control {

TargetGraspPoints target_grasp(const LandmarkSegment& landmark, const TargetGraspParams& params) {
  TargetGraspPoints out;
  out.centre_m = landmark.centre_m + params.landmark_distance_m * landmark.normal;  // eq. 6.7
  const Eigen::Vector3d half = params.side * 0.5 * params.grasp_size_m * landmark.direction;
  out.g1_m = out.centre_m + half;  // eq. 6.8
  out.g2_m = out.centre_m - half;  // eq. 6.9
  return out;
}

}  // namespace agarre::control
