#include "control_scene.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <sstream>
#include <stdexcept>

#include "agarre/vision/calibration_io_xml.hpp"
#include "kinematic_plant.hpp"

namespace agarre::control::testing {

namespace {

constexpr double kDegToRad = std::numbers::pi / 180.0;

double max_pixel_distance(const ServoFeatures& f, const ServoTarget& t) {
  double worst = 0.0;
  for (int i = 0; i < f.point_count; ++i) {
    const StereoPixel& a = f.points[static_cast<std::size_t>(i)];
    const StereoPixel& b = t.points[static_cast<std::size_t>(i)].pixels;
    worst = std::max({worst, std::hypot(a.left.u_px - b.left.u_px, a.left.v_px - b.left.v_px),
                      std::hypot(a.right.u_px - b.right.u_px, a.right.v_px - b.right.v_px)});
  }
  return std::isfinite(worst) ? worst : std::numeric_limits<double>::infinity();
}

}  // namespace

vision::StereoCalibration sim_calibration() {
  const auto read = vision::read_stereo_calibration_xml(AGARRE_SIM_STEREO_HEAD_CALIBRATION);
  if (!read.ok()) throw std::runtime_error("cannot read " AGARRE_SIM_STEREO_HEAD_CALIBRATION);
  return *read.model;
}

std::vector<Eigen::Vector3d> grasp_scene_points(const vision::StereoCalibration& truth) {
  const Eigen::Vector3d centre_left{0.03, 0.0, 0.25};
  const double a = 20.0 * kDegToRad;
  const Eigen::Vector3d along{std::cos(a), std::sin(a), 0.0};
  const Eigen::Vector3d across{-std::sin(a), std::cos(a), 0.0};
  const std::vector<Eigen::Vector3d> in_left = {
      centre_left - 0.025 * along, centre_left + 0.025 * along,  // grasp points
      centre_left - 0.025 * along - 0.015 * across, centre_left + 0.025 * along - 0.015 * across,
      centre_left + 0.025 * along + 0.025 * across, centre_left - 0.025 * along + 0.025 * across};
  std::vector<Eigen::Vector3d> world;  // world = end effector at the goal
  for (const Eigen::Vector3d& p : in_left) world.push_back(truth.left_configuration->to_end_effector(p));
  return world;
}

ServoTarget scene_target(const vision::StereoCalibration& truth, const vision::StereoCalibration& controller,
                         int point_count) {
  const KinematicPlant at_goal(truth, grasp_scene_points(truth), vision::RigidTransform());
  const ServoFeatures goal = at_goal.observe(point_count);
  ServoTargetResult r = make_servo_target(controller.head, goal.points.data(), point_count);
  if (!r.target) throw std::runtime_error("scene target: " + r.error);
  return *r.target;
}

vision::RigidTransform pose_offset(double dx, double dy, double dz, double rx_deg, double ry_deg, double rz_deg) {
  return vision::RigidTransform::from_rpy({dx, dy, dz}, {rz_deg * kDegToRad, ry_deg * kDegToRad, rx_deg * kDegToRad});
}

std::string CalibrationError::name() const {
  std::ostringstream out;
  out << "f x" << focal_scale << ", b " << (baseline_delta_m >= 0 ? "+" : "") << baseline_delta_m * 1000 << " mm, mount "
      << (mount_angle_deg >= 0 ? "+" : "") << mount_angle_deg << " deg " << (mount_shift_m >= 0 ? "+" : "")
      << mount_shift_m * 1000 << " mm" << (independent_mounts ? " (left), opposite (right)" : " (both)");
  return out.str();
}

vision::StereoCalibration with_error(const vision::StereoCalibration& truth, const CalibrationError& e) {
  vision::StereoCalibration c = truth;
  for (vision::CameraIntrinsics* camera : {&c.head.left, &c.head.right}) {
    camera->f_m *= e.focal_scale;  // fx = f k_u / d_u: scales fx and fy alike
  }
  c.head.baseline_m += e.baseline_delta_m;
  const double angle = e.mount_angle_deg * kDegToRad;
  int sign = 1;
  for (std::optional<vision::CameraConfiguration>* config : {&c.left_configuration, &c.right_configuration}) {
    vision::CameraConfiguration& m = **config;
    m.alpha_rad += sign * angle;
    m.beta_rad += sign * angle;
    m.gamma_rad += sign * angle;
    m.tx_m += sign * e.mount_shift_m;
    m.ty_m += sign * e.mount_shift_m;
    m.tz_m += sign * e.mount_shift_m;
    if (e.independent_mounts) sign = -sign;
  }
  return c;
}

ClosedLoopResult run_closed_loop(const vision::StereoCalibration& truth, const vision::StereoCalibration& controller,
                                 const ControlLawParams& params, const vision::RigidTransform& initial,
                                 int point_count, int max_iterations) {
  const ServoTarget target = scene_target(truth, controller, point_count);
  KinematicPlant plant(truth, grasp_scene_points(truth), initial);
  ControlLaw law(controller, params);
  ClosedLoopResult r;
  r.initial_error_px = max_pixel_distance(plant.observe(point_count), target);
  for (r.iterations = 1; r.iterations <= max_iterations; ++r.iterations) {
    const ControlOutput& out = law.step(plant.observe(point_count), target);
    r.status = out.status;
    r.reason = out.reason;
    r.max_rank_seen = std::max<double>(r.max_rank_seen, out.rank);
    if (out.status != ServoStatus::running) break;
    r.peak_linear_speed_m_s = std::max(r.peak_linear_speed_m_s, out.command.head<3>().norm());
    plant.apply(out.command, params.period_s);
  }
  r.iterations = std::min(r.iterations, max_iterations);
  r.final_error_px = max_pixel_distance(plant.observe(point_count), target);
  const vision::RigidTransform& pose = plant.world_from_end_effector();
  r.translation_error_m = pose.translation_m().norm();
  r.rotation_error_deg = pose.rotation_angle_rad() / kDegToRad;
  return r;
}

}  // namespace agarre::control::testing
