#include "kinematic_plant.hpp"

#include <cmath>
#include <limits>
#include <stdexcept>

#include <Eigen/Geometry>

#include "agarre/vision/projection.hpp"

namespace agarre::control::testing {

namespace {

Eigen::Matrix3d skew(const Eigen::Vector3d& w) {
  Eigen::Matrix3d m;
  m << 0.0, -w.z(), w.y(), w.z(), 0.0, -w.x(), -w.y(), w.x(), 0.0;
  return m;
}

}  // namespace

vision::RigidTransform exp_twist(const Twist& twist, double dt) {
  const Eigen::Vector3d v = twist.head<3>() * dt;
  const Eigen::Vector3d w = twist.tail<3>() * dt;
  const double theta = w.norm();
  if (theta < 1e-12) return vision::RigidTransform(Eigen::Matrix3d::Identity(), v);
  const Eigen::Matrix3d k = skew(w / theta);
  const Eigen::Matrix3d r = Eigen::AngleAxisd(theta, w / theta).toRotationMatrix();
  // Left Jacobian of SO(3): the translation of exp([ω v]) (Rodrigues for SE(3)).
  const Eigen::Matrix3d j =
      Eigen::Matrix3d::Identity() + (1.0 - std::cos(theta)) / theta * k + (theta - std::sin(theta)) / theta * k * k;
  return vision::RigidTransform(r, j * v);
}

KinematicPlant::KinematicPlant(vision::StereoCalibration truth, std::vector<Eigen::Vector3d> object_points_world,
                               vision::RigidTransform world_from_end_effector)
    : truth_(std::move(truth)),
      points_world_(std::move(object_points_world)),
      world_from_end_effector_(world_from_end_effector) {
  if (!truth_.has_configuration()) throw std::invalid_argument("the plant needs both camera configurations");
}

Eigen::Vector3d KinematicPlant::in_camera(int point, vision::CameraSide side) const {
  const Eigen::Vector3d in_e = world_from_end_effector_.inverse().apply(points_world_.at(static_cast<std::size_t>(point)));
  return truth_.configuration(side)->to_camera(in_e);
}

ServoFeatures KinematicPlant::observe(int point_count) const {
  ServoFeatures f;
  f.point_count = point_count;
  const double nan = std::numeric_limits<double>::quiet_NaN();
  for (int i = 0; i < point_count; ++i) {
    StereoPixel& p = f.points[static_cast<std::size_t>(i)];
    for (const vision::CameraSide side : {vision::CameraSide::left, vision::CameraSide::right}) {
      const vision::Projection proj = vision::project(truth_.head.camera(side), in_camera(i, side));
      const vision::Pixel px = proj.has_pixel() ? proj.pixel : vision::Pixel{nan, nan};
      (side == vision::CameraSide::left ? p.left : p.right) = px;
    }
  }
  return f;
}

void KinematicPlant::apply(const Twist& command, double dt) {
  world_from_end_effector_ = world_from_end_effector_ * exp_twist(command, dt);
}

}  // namespace agarre::control::testing
