// One control-law step (thesis §6.5.3) in 4 and 6 d.o.f. on the closed-loop scene, in steady
// state (the target unchanged: L_s^† is kept) and with a new target every step (L_s and its SVD
// recomputed, which is what vpServo::computeControlLaw does on every call), against ViSP 3.5's
// vpServo on the same stacked features. The target is under 5 µs per step.
#include <benchmark/benchmark.h>

#include <vector>

#include "agarre/control/control_law.hpp"
#include "control_scene.hpp"
#include "kinematic_plant.hpp"
#ifdef AGARRE_BENCH_WITH_VISP
#include "visp_reference.hpp"
#endif

namespace {

using namespace agarre;
using namespace agarre::control;

const vision::StereoCalibration& calibration() {
  static const vision::StereoCalibration c = testing::sim_calibration();
  return c;
}

// Frames seen along a closed loop from a start near the goal (the features change every step).
std::vector<ServoFeatures> frames(DofMode dof, int points) {
  ControlLawParams p;
  p.dof = dof;
  p.gain = 2.5;
  ControlLaw law(calibration(), p);
  const ServoTarget target = testing::scene_target(calibration(), calibration(), points);
  testing::KinematicPlant plant(calibration(), testing::grasp_scene_points(calibration()),
                                testing::pose_offset(0.015, -0.01, 0.01, dof == DofMode::six ? 3 : 0, 0, 10));
  std::vector<ServoFeatures> out;
  for (int i = 0; i < 32; ++i) {
    out.push_back(plant.observe(points));
    plant.apply(law.step(out.back(), target).command, p.period_s);
  }
  return out;
}

ControlLawParams bench_params(DofMode dof) {
  ControlLawParams p;
  p.dof = dof;
  p.gain = 2.5;
  p.limits.max_linear_speed_m_s = 0.2;
  p.limits.max_angular_speed_rad_s = 1.0;
  p.limits.max_linear_acceleration_m_s2 = 2.0;
  p.limits.max_angular_acceleration_rad_s2 = 10.0;
  return p;
}

void BM_ControlLawStep(benchmark::State& state) {
  const DofMode dof = state.range(0) == 4 ? DofMode::four : DofMode::six;
  const int points = static_cast<int>(state.range(1));
  const bool new_target_every_step = state.range(2) != 0;
  const std::vector<ServoFeatures> seen = frames(dof, points);
  const ServoTarget target = testing::scene_target(calibration(), calibration(), points);
  ServoTarget other = target;
  other.points[0].pixels.left.u_px += 0.25;
  ControlLaw law(calibration(), bench_params(dof));
  std::size_t i = 0;
  for (auto _ : state) {
    const ServoTarget& t = new_target_every_step && (i & 1) ? other : target;
    const ControlOutput& out = law.step(seen[i % seen.size()], t);
    benchmark::DoNotOptimize(out.command.data());
    if (out.status == ServoStatus::features_lost || out.status == ServoStatus::invalid_target) {
      state.SkipWithError(out.reason.c_str());
      break;
    }
    ++i;
  }
  state.counters["rank"] = law.output().rank;
}
// (dof, points, new target every step)
BENCHMARK(BM_ControlLawStep)
    ->Args({4, 2, 0})
    ->Args({6, 2, 0})
    ->Args({6, 6, 0})
    ->Args({4, 2, 1})
    ->Args({6, 2, 1})
    ->Args({6, 6, 1})
    ->ArgNames({"dof", "points", "new_target"})
    ->Unit(benchmark::kMicrosecond);

#ifdef AGARRE_BENCH_WITH_VISP
visp_reference::CameraFeatures camera_features(const ServoFeatures& f, const ServoTarget& t, vision::CameraSide side) {
  visp_reference::CameraFeatures c;
  const bool left = side == vision::CameraSide::left;
  c.c_T_e = calibration().configuration(side)->camera_from_end_effector().matrix();
  const vision::CameraIntrinsics& camera = calibration().head.camera(side);
  for (int i = 0; i < t.point_count; ++i) {
    const auto k = static_cast<std::size_t>(i);
    c.current.push_back(camera.normalised(left ? f.points[k].left : f.points[k].right));
    c.target.push_back(camera.normalised(left ? t.points[k].pixels.left : t.points[k].pixels.right));
    c.target_depth_m.push_back(left ? t.points[k].left_depth_m : t.points[k].right_depth_m);
  }
  return c;
}

// vpServo::computeControlLaw on the stacked features of both cameras (EYEINHAND_L_cVe_eJe).
void BM_VispComputeControlLaw(benchmark::State& state) {
  const DofMode dof = state.range(0) == 4 ? DofMode::four : DofMode::six;
  const int points = static_cast<int>(state.range(1));
  const ServoTarget target = testing::scene_target(calibration(), calibration(), points);
  const ServoFeatures f = frames(dof, points)[3];
  visp_reference::StereoServoProblem problem;
  problem.dofs = dof_count(dof);
  problem.gain = 2.5;
  problem.left = camera_features(f, target, vision::CameraSide::left);
  problem.right = camera_features(f, target, vision::CameraSide::right);
  visp_reference::StereoServo servo(problem);
  for (auto _ : state) {
    const Eigen::VectorXd v = servo.compute_control_law();
    benchmark::DoNotOptimize(v.data());
  }
}
BENCHMARK(BM_VispComputeControlLaw)
    ->Args({4, 2})
    ->Args({6, 2})
    ->Args({6, 6})
    ->ArgNames({"dof", "points"})
    ->Unit(benchmark::kMicrosecond);
#endif

}  // namespace
