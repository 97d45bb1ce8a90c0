// A kinematic plant for closed-loop tests of the control law: an end effector whose pose
// integrates the commanded velocity screw, two cameras rigidly mounted on it through their
// true ^cT_e, and object points fixed in the world that the cameras project. No rendering, no
// dynamics: what the control law sees is exactly the projection of the points.
#pragma once

#include <vector>

#include <Eigen/Core>

#include "agarre/control/servo_dimensions.hpp"
#include "agarre/control/visual_features.hpp"
#include "agarre/vision/rigid_transform.hpp"
#include "agarre/vision/stereo_calibration.hpp"

namespace agarre::control::testing {

class KinematicPlant {
 public:
  // `truth` holds the true intrinsics and camera configurations (both required).
  KinematicPlant(vision::StereoCalibration truth, std::vector<Eigen::Vector3d> object_points_world,
                 vision::RigidTransform world_from_end_effector);

  // The object points in both images (the first point_count of them, at most kMaxFeaturePoints).
  // A point behind a camera gets NaN coordinates (a tracker would lose it).
  ServoFeatures observe(int point_count) const;
  // The same point in the frame of a camera.
  Eigen::Vector3d in_camera(int point, vision::CameraSide side) const;

  // Moves the end effector by the body screw `command` ((V, ω) in its own frame) for `dt`:
  // ^wT_e <- ^wT_e exp(ξ dt), exact for a constant screw over the step.
  void apply(const Twist& command, double dt);

  const vision::RigidTransform& world_from_end_effector() const { return world_from_end_effector_; }
  const vision::StereoCalibration& truth() const { return truth_; }

 private:
  vision::StereoCalibration truth_;
  std::vector<Eigen::Vector3d> points_world_;
  vision::RigidTransform world_from_end_effector_;
};

// The SE(3) exponential of a body screw times dt, as ^{e(t)}T_{e(t+dt)}.
vision::RigidTransform exp_twist(const Twist& twist, double dt);

}  // namespace agarre::control::testing
