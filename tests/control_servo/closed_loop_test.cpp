// Closed loop on the kinematic plant (issue 6): the 4- and 6-d.o.f. laws drive the end effector
// from a set of initial poses until the grasp points reach their targets in both images.
// Noise-free projections; the tolerances are on the pixel error and the number of steps.
#include <catch2/catch.hpp>

#include <iostream>

#include <Eigen/Geometry>

#include "agarre/control/control_law.hpp"
#include "control_scene.hpp"

using namespace agarre;
using namespace agarre::control;

namespace {

const vision::StereoCalibration& calib() {
  static const vision::StereoCalibration c = testing::sim_calibration();
  return c;
}

ControlLawParams servo_params(DofMode dof) {
  ControlLawParams p;
  p.dof = dof;
  p.gain = 2.5;  // λ period = 0.1 per step at 25 Hz
  p.period_s = 0.04;
  p.convergence.converged_error_px = 0.1;
  p.convergence.converged_cycles = 3;
  return p;
}

// Initial poses of the end effector around the goal: (dx, dy, dz) m, (rx, ry, rz) degrees.
struct Start {
  double dx, dy, dz, rx, ry, rz;
};
constexpr Start kPlanarStarts[] = {
    {0.015, -0.01, -0.02, 0, 0, 15}, {-0.02, 0.01, 0.03, 0, 0, -20}, {0.0, 0.0, 0.04, 0, 0, 25},
    {0.015, 0.015, -0.015, 0, 0, -10}, {-0.01, -0.015, 0.0, 0, 0, 30}, {0.025, 0.0, -0.03, 0, 0, 0},
};
constexpr Start kTiltedStarts[] = {
    {0.015, -0.01, -0.02, 5, -4, 15}, {-0.02, 0.01, 0.03, -6, 5, -20}, {0.0, 0.01, 0.02, 8, 0, 20},
    {0.015, 0.0, -0.015, 0, 7, -10},  {-0.01, -0.015, 0.01, -5, -6, 25},
};

vision::RigidTransform pose(const Start& s) { return testing::pose_offset(s.dx, s.dy, s.dz, s.rx, s.ry, s.rz); }

}  // namespace

TEST_CASE("the 4-d.o.f. law converges from planar initial poses") {
  for (const Start& s : kPlanarStarts) {
    const testing::ClosedLoopResult r =
        testing::run_closed_loop(calib(), calib(), servo_params(DofMode::four), pose(s), 2, 400);
    INFO("start (" << s.dx << ", " << s.dy << ", " << s.dz << ") m, rz " << s.rz << " deg: " << to_string(r.status)
                   << " " << r.reason << ", " << r.iterations << " steps, " << r.initial_error_px << " -> "
                   << r.final_error_px << " px");
    std::cout << "[closed loop] 4-dof | (" << s.dx * 1000 << ", " << s.dy * 1000 << ", " << s.dz * 1000 << ") mm, rz "
              << s.rz << " deg | " << r.initial_error_px << " px | " << r.iterations << " | " << r.final_error_px
              << " px | " << r.translation_error_m * 1000 << " mm, " << r.rotation_error_deg << " deg |\n";
    CHECK(r.status == ServoStatus::converged);
    CHECK(r.final_error_px < 0.1);
    CHECK(r.iterations < 150);
    // Four d.o.f. and a pose reachable with them: the end effector is back at the goal.
    CHECK(r.translation_error_m < 1e-4);
    CHECK(r.rotation_error_deg < 0.05);
  }
}

TEST_CASE("the 6-d.o.f. law converges in the images from tilted initial poses, with or without extra points") {
  const int points = GENERATE(2, 2 + testing::kSceneExtraPoints);
  for (const Start& s : kTiltedStarts) {
    const testing::ClosedLoopResult r =
        testing::run_closed_loop(calib(), calib(), servo_params(DofMode::six), pose(s), points, 400);
    INFO(points << " points, start (" << s.dx << ", " << s.dy << ", " << s.dz << ") m, (" << s.rx << ", " << s.ry
                << ", " << s.rz << ") deg: " << to_string(r.status) << " " << r.reason << ", " << r.iterations
                << " steps, " << r.final_error_px << " px, pose error " << r.translation_error_m * 1000 << " mm "
                << r.rotation_error_deg << " deg");
    std::cout << "[closed loop] 6-dof, " << points << " points | (" << s.dx * 1000 << ", " << s.dy * 1000 << ", "
              << s.dz * 1000 << ") mm, (" << s.rx << ", " << s.ry << ", " << s.rz << ") deg | " << r.initial_error_px
              << " px | " << r.iterations << " | " << r.final_error_px << " px | " << r.translation_error_m * 1000
              << " mm, " << r.rotation_error_deg << " deg |\n";
    CHECK(r.status == ServoStatus::converged);
    CHECK(r.final_error_px < 0.1);
    CHECK(r.iterations < 150);
    if (points > 2) {  // all six observable: the pose itself is recovered
      CHECK(r.translation_error_m < 2e-4);
      CHECK(r.rotation_error_deg < 0.05);
    }
  }
}

TEST_CASE("measured: with two points a tilt about the grasp line stays, extra points remove it") {
  // Turn the start about the grasp line itself (through the grasp centre) by 8 degrees.
  const std::vector<Eigen::Vector3d> p = testing::grasp_scene_points(calib());
  const Eigen::Vector3d axis = (p[1] - p[0]).normalized();
  const Eigen::Vector3d centre = 0.5 * (p[0] + p[1]);
  const Eigen::Matrix3d r = Eigen::AngleAxisd(8.0 * 3.14159265358979 / 180.0, axis).toRotationMatrix();
  const vision::RigidTransform about_line(r, centre - r * centre);
  const vision::RigidTransform start = testing::pose_offset(0.01, -0.01, 0.02, 0, 0, 10) * about_line;

  const auto two = testing::run_closed_loop(calib(), calib(), servo_params(DofMode::six), start, 2, 400);
  const auto six = testing::run_closed_loop(calib(), calib(), servo_params(DofMode::six), start,
                                            2 + testing::kSceneExtraPoints, 400);
  std::cout << "[closed loop] 6-dof from an 8 deg tilt about the grasp line: 2 points -> " << two.iterations
            << " steps, " << two.final_error_px << " px, residual " << two.rotation_error_deg << " deg / "
            << two.translation_error_m * 1000 << " mm; 6 points -> " << six.iterations << " steps, "
            << six.final_error_px << " px, residual " << six.rotation_error_deg << " deg / "
            << six.translation_error_m * 1000 << " mm\n";
  CHECK(two.status == ServoStatus::converged);
  CHECK(six.status == ServoStatus::converged);
  CHECK(two.rotation_error_deg > 6.0);   // the unobservable tilt is (nearly) all still there
  CHECK(six.rotation_error_deg < 0.05);  // observable, hence corrected
}

TEST_CASE("the adaptive gain converges in fewer steps than its smallest constant gain, with a bounded speed") {
  ControlLawParams constant = servo_params(DofMode::four);
  constant.gain = 1.0;
  ControlLawParams adaptive = constant;
  adaptive.adaptive_gain = AdaptiveGain{5.0, 1.0, 40.0};
  const vision::RigidTransform start = pose(kPlanarStarts[1]);
  const auto c = testing::run_closed_loop(calib(), calib(), constant, start, 2, 600);
  const auto a = testing::run_closed_loop(calib(), calib(), adaptive, start, 2, 600);
  std::cout << "[closed loop] 4-dof, constant gain 1: " << c.iterations << " steps, peak " << c.peak_linear_speed_m_s
            << " m/s; adaptive gain (5, 1, 40): " << a.iterations << " steps, peak " << a.peak_linear_speed_m_s << " m/s\n";
  CHECK(c.status == ServoStatus::converged);
  CHECK(a.status == ServoStatus::converged);
  CHECK(a.iterations < c.iterations);

  ControlLawParams limited = servo_params(DofMode::four);
  limited.limits.max_linear_speed_m_s = 0.05;
  limited.limits.max_linear_acceleration_m_s2 = 0.5;
  const auto l = testing::run_closed_loop(calib(), calib(), limited, start, 2, 600);
  std::cout << "[closed loop] 4-dof, gain 2.5, |V| <= 0.05 m/s, |dV/dt| <= 0.5 m/s2: " << l.iterations << " steps, peak "
            << l.peak_linear_speed_m_s << " m/s\n";
  CHECK(l.status == ServoStatus::converged);
  CHECK(l.peak_linear_speed_m_s <= 0.05 + 1e-12);
}

TEST_CASE("a start that takes a point off an image is reported as features lost, not servoed") {
  const auto r = testing::run_closed_loop(calib(), calib(), servo_params(DofMode::four),
                                          testing::pose_offset(0.2, 0, 0, 0, 0, 0), 2, 10);
  CHECK(r.status == ServoStatus::features_lost);
  CHECK(r.iterations == 1);
  CHECK_THAT(r.reason, Catch::Matchers::Contains("off the image"));
}
