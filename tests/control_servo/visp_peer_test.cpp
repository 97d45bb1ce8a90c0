// Peer check against ViSP 3.5 (issue 6) on hundreds of random stereo configurations, to 1e-9:
// point interaction matrices (vpFeaturePoint, after the sign convention: the thesis's matrix is
// minus ViSP's), velocity twist transforms (vpVelocityTwistMatrix), stacked stereo matrices,
// pseudo-inverses (vpMatrix::pseudoInverse) and control outputs (vpServo). vpServo holds one
// cVe, so the stereo task is stacked: each point of each camera is a vpGenericFeature whose
// interaction matrix is ViSP's point matrix times that camera's cVe, and the servo runs
// EYEINHAND_L_cVe_eJe with cVe = I and eJe = I (6 d.o.f.) or the (Vx, Vy, Vz, ωz) selection.
#include <catch2/catch.hpp>

#include <cmath>
#include <random>
#include <vector>

#include "agarre/control/control_law.hpp"
#include "agarre/control/interaction_matrix.hpp"
#include "agarre/control/velocity_twist.hpp"
#include "agarre/vision/projection.hpp"
#include "visp_reference.hpp"

using namespace agarre;
using namespace agarre::control;

namespace {

constexpr int kConfigurations = 300;
constexpr double kTolerance = 1e-9;

template <class A, class B>
double max_difference(const A& ours, const B& theirs, double sign = 1.0) {
  REQUIRE(ours.rows() == theirs.rows());
  REQUIRE(ours.cols() == theirs.cols());
  return (ours - sign * theirs).cwiseAbs().maxCoeff();
}

// A random stereo head on a random end effector, with 2..8 points in front of both cameras and
// on both images (targets), and current points near them.
struct RandomSetup {
  vision::StereoCalibration calibration;
  ServoTarget target;
  ServoFeatures features;
  std::array<PointAtDepth, kMaxFeaturePoints> left{};   // the targets where L is evaluated
  std::array<PointAtDepth, kMaxFeaturePoints> right{};
};

RandomSetup random_setup(std::mt19937& rng, int point_count) {
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  RandomSetup s;
  vision::StereoHead& head = s.calibration.head;
  for (vision::CameraIntrinsics* c : {&head.left, &head.right}) {
    *c = vision::CameraIntrinsics::centred(0.004 + 0.002 * unit(rng), 6e-6, 640, 480);
    c->ku = 1.0 + 0.05 * unit(rng);
    c->u0_px += 20.0 * unit(rng);
    c->v0_px += 20.0 * unit(rng);
  }
  head.baseline_m = 0.09 + 0.06 * unit(rng);
  const vision::CameraConfiguration left{0.1 * unit(rng), 0.1 * unit(rng), 0.1 + 0.05 * unit(rng),
                                         3.14159 * unit(rng), 0.3 * unit(rng), 0.3 * unit(rng)};
  // The right camera: b along X of the left one, slightly turned (a real head is not ideal).
  const vision::RigidTransform r_T_l =
      vision::RigidTransform::from_rpy({-head.baseline_m, 0.005 * unit(rng), 0.005 * unit(rng)},
                                       {0.02 * unit(rng), 0.02 * unit(rng), 0.02 * unit(rng)});
  s.calibration.left_configuration = left;
  s.calibration.right_configuration =
      vision::CameraConfiguration::from_transform(r_T_l * left.camera_from_end_effector());

  s.target.point_count = s.features.point_count = point_count;
  for (int i = 0; i < point_count;) {
    const double z = 0.6 + 0.4 * unit(rng);
    const Eigen::Vector3d pl{z * 0.3 * unit(rng), z * 0.25 * unit(rng), z};
    const Eigen::Vector3d pr = r_T_l.apply(pl);
    const vision::Projection ql = vision::project(head.left, pl);
    const vision::Projection qr = vision::project(head.right, pr);
    if (!ql.ok() || !qr.ok()) continue;
    const auto k = static_cast<std::size_t>(i);
    s.target.points[k] = {{ql.pixel, qr.pixel}, pl.z(), pr.z()};
    s.left[k] = {pl.x() / pl.z(), pl.y() / pl.z(), pl.z()};
    s.right[k] = {pr.x() / pr.z(), pr.y() / pr.z(), pr.z()};
    const auto near = [&](const vision::Pixel& p) {
      return vision::Pixel{std::clamp(p.u_px + 30.0 * unit(rng), 0.0, 639.0), std::clamp(p.v_px + 30.0 * unit(rng), 0.0, 479.0)};
    };
    s.features.points[k] = {near(ql.pixel), near(qr.pixel)};
    ++i;
  }
  return s;
}

Eigen::Matrix<double, 6, 4> four_dof_selection() {
  Eigen::Matrix<double, 6, 4> s = Eigen::Matrix<double, 6, 4>::Zero();
  s(0, 0) = s(1, 1) = s(2, 2) = s(5, 3) = 1.0;
  return s;
}

// ViSP's stacked L cVe (camera-motion convention), rows in our order.
Eigen::MatrixXd visp_stacked(const RandomSetup& s, DofMode dof) {
  const int n = s.target.point_count;
  const Eigen::Matrix<double, 6, 6> l_V_e =
      visp_reference::velocity_twist(s.calibration.left_configuration->camera_from_end_effector().matrix());
  const Eigen::Matrix<double, 6, 6> r_V_e =
      visp_reference::velocity_twist(s.calibration.right_configuration->camera_from_end_effector().matrix());
  Eigen::MatrixXd stacked(4 * n, dof_count(dof));
  for (int side = 0; side < 2; ++side) {
    for (int i = 0; i < n; ++i) {
      const PointAtDepth& p = (side == 0 ? s.left : s.right)[static_cast<std::size_t>(i)];
      const Eigen::Matrix<double, 2, 6> l = visp_reference::point_interaction(p.x, p.y, p.depth_m) * (side == 0 ? l_V_e : r_V_e);
      if (dof == DofMode::four) {
        stacked.middleRows<2>(2 * (side * n + i)) = l * four_dof_selection();
      } else {
        stacked.middleRows<2>(2 * (side * n + i)) = l;
      }
    }
  }
  return stacked;
}

visp_reference::CameraFeatures camera_features(const RandomSetup& s, vision::CameraSide side) {
  visp_reference::CameraFeatures c;
  const bool left = side == vision::CameraSide::left;
  c.c_T_e = s.calibration.configuration(side)->camera_from_end_effector().matrix();
  const vision::CameraIntrinsics& camera = s.calibration.head.camera(side);
  for (int i = 0; i < s.target.point_count; ++i) {
    const auto k = static_cast<std::size_t>(i);
    c.current.push_back(camera.normalised(left ? s.features.points[k].left : s.features.points[k].right));
    c.target.push_back(camera.normalised(left ? s.target.points[k].pixels.left : s.target.points[k].pixels.right));
    c.target_depth_m.push_back(left ? s.target.points[k].left_depth_m : s.target.points[k].right_depth_m);
  }
  return c;
}

}  // namespace

TEST_CASE("point interaction matrices are minus vpFeaturePoint's") {
  std::mt19937 rng(2024);
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  double worst = 0.0;
  for (int i = 0; i < kConfigurations; ++i) {
    const PointAtDepth p{0.5 * unit(rng), 0.5 * unit(rng), 1.0 + 0.8 * unit(rng)};
    const Eigen::Matrix<double, 2, 6> theirs = visp_reference::point_interaction(p.x, p.y, p.depth_m);
    worst = std::max(worst, max_difference(point_interaction_6dof(p), theirs, -1.0));
    const Eigen::Matrix<double, 2, 4> theirs4 = theirs * four_dof_selection();
    worst = std::max(worst, max_difference(point_interaction_4dof(p), theirs4, -1.0));
  }
  CHECK(worst < kTolerance);
}

TEST_CASE("velocity twist transforms equal vpVelocityTwistMatrix") {
  std::mt19937 rng(2025);
  double worst = 0.0;
  for (int i = 0; i < kConfigurations; ++i) {
    const RandomSetup s = random_setup(rng, 2);
    for (const auto& c : {*s.calibration.left_configuration, *s.calibration.right_configuration}) {
      const Eigen::Matrix<double, 6, 6> theirs = visp_reference::velocity_twist(c.camera_from_end_effector().matrix());
      worst = std::max(worst, max_difference(end_effector_to_camera_twist(c), theirs));
    }
  }
  CHECK(worst < kTolerance);
}

TEST_CASE("stacked stereo matrices and their pseudo-inverses equal ViSP's") {
  std::mt19937 rng(2026);
  double worst_l = 0.0;
  double worst_pinv = 0.0;
  int rank5 = 0;
  for (int i = 0; i < kConfigurations; ++i) {
    const RandomSetup s = random_setup(rng, 2 + i % 7);
    const DofMode dof = i % 2 == 0 ? DofMode::four : DofMode::six;
    const Eigen::MatrixXd theirs = visp_stacked(s, dof);
    const visp_reference::PseudoInverse theirs_pinv = visp_reference::pseudo_inverse(theirs, 1e-6);
    const int n = s.target.point_count;
    const auto& lc = *s.calibration.left_configuration;
    const auto& rc = *s.calibration.right_configuration;
    auto compare = [&](auto& ours, auto& inverse) {
      stereo_interaction_matrix(s.left.data(), s.right.data(), n, lc, rc, ours);
      worst_l = std::max(worst_l, max_difference(ours, theirs, -1.0));
      const auto& r = inverse.compute(ours);
      CHECK(static_cast<unsigned>(r.rank) == theirs_pinv.rank);
      rank5 += r.rank == 5;
      // pinv(-A) = -pinv(A); relative to the entries' size.
      const double scale = std::max(1.0, theirs_pinv.pseudo_inverse.cwiseAbs().maxCoeff());
      worst_pinv = std::max(worst_pinv, max_difference(r.pseudo_inverse, theirs_pinv.pseudo_inverse, -1.0) / scale);
    };
    if (dof == DofMode::four) {
      StackedMatrix<4> ours;
      PseudoInverse<4> inverse;
      compare(ours, inverse);
    } else {
      StackedMatrix<6> ours;
      PseudoInverse<6> inverse;
      compare(ours, inverse);
    }
  }
  CHECK(worst_l < kTolerance);
  CHECK(worst_pinv < kTolerance);
  CHECK(rank5 > 10);  // the 2-point 6-d.o.f. cases are rank 5 in both libraries
}

TEST_CASE("control outputs equal vpServo's with the stacked features of both cameras") {
  std::mt19937 rng(2027);
  double worst = 0.0;
  int two_point_six_dof = 0;
  for (int i = 0; i < kConfigurations; ++i) {
    const RandomSetup s = random_setup(rng, 2 + i % 7);
    const DofMode dof = i % 2 == 0 ? DofMode::four : DofMode::six;
    const bool adaptive = i % 3 == 0;
    ControlLawParams params;
    params.dof = dof;
    params.gain = 0.8;
    params.smooth_features = false;  // vpServo has no eq. 6.33
    if (adaptive) params.adaptive_gain = AdaptiveGain{4.0, 0.4, 30.0};
    ControlLaw law(s.calibration, params);
    const ControlOutput& ours = law.step(s.features, s.target);
    REQUIRE(ours.status == ServoStatus::running);
    two_point_six_dof += dof == DofMode::six && s.target.point_count == 2;

    visp_reference::StereoServoProblem problem;
    problem.dofs = dof_count(dof);
    problem.gain = 0.8;
    problem.adaptive = adaptive;
    problem.left = camera_features(s, vision::CameraSide::left);
    problem.right = camera_features(s, vision::CameraSide::right);
    visp_reference::StereoServo servo(problem);
    const Eigen::VectorXd v = servo.compute_control_law();
    REQUIRE(v.size() == problem.dofs);
    const int map[6] = {0, 1, 2, problem.dofs == 4 ? 5 : 3, 4, 5};
    const double scale = std::max(1.0, v.cwiseAbs().maxCoeff());
    double here = 0.0;
    for (int k = 0; k < problem.dofs; ++k) here = std::max(here, std::abs(ours.command(map[k]) - v(k)) / scale);
    worst = std::max(worst, here);
  }
  CHECK(worst < kTolerance);
  CHECK(two_point_six_dof > 10);  // the rank-5 case, where the grasp line's rotation is removed
}
