// The grasp execution's loop through the components: control.target_generator computes the
// target from the grasp and the object seen by both cameras and the landmark, control.visual_servo
// commands the end effector, a kinematic plant (tests/control_common) integrates the commanded
// screw and its cameras project the object again. The target generator's rule holds the target
// while the grasp is tracked; the error decreases until `converged` is raised, once.
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include "agarre/vision/projection.hpp"
#include "control_fixture.hpp"
#include "control_scene.hpp"
#include "kinematic_plant.hpp"

using namespace agarre;
using namespace agarre::control;
using namespace agarre::control::test;

namespace {

const Wiring kEdges = {
    {"feeder.left_grasp", "generator.left_grasp"},
    {"feeder.right_grasp", "generator.right_grasp"},
    {"feeder.left_object", "generator.left_object"},
    {"feeder.right_object", "generator.right_object"},
    {"feeder.tracking_status", "generator.tracking_status"},
    {"generator.target", "servo.target"},
    {"feeder.left_grasp", "servo.left_grasp"},
    {"feeder.right_grasp", "servo.right_grasp"},
};

// The scene object of the target library's tests (30 cm away, turned by `angle_deg`): its grasp
// points first, then its outline densified, in the world frame (= the end effector's start pose).
struct Scene {
  std::vector<Eigen::Vector3d> world;  // [0], [1] grasp points, then the outline
};

Scene scene(const vision::StereoCalibration& truth, double angle_deg, const Eigen::Vector3d& origin_left_m) {
  testing::PlanarObject object = testing::scene_object();
  object.angle_deg = angle_deg;
  object.origin_left_m = origin_left_m;
  Scene s;
  auto add = [&](const Eigen::Vector2d& p) {
    s.world.push_back(truth.left_configuration->to_end_effector(object.in_left(p)));
  };
  add(object.g1);
  add(object.g2);
  const std::size_t n = object.outline.size();
  for (std::size_t i = 0; i < n; ++i)
    for (int k = 0; k < 60; ++k)
      add(object.outline[i] + (object.outline[(i + 1) % n] - object.outline[i]) * (k / 60.0));
  return s;
}

vision::Pixel seen(const testing::KinematicPlant& plant, int point, vision::CameraSide side) {
  const vision::Projection p = vision::project(plant.truth().head.camera(side), plant.in_camera(point, side));
  if (!p.has_pixel()) throw std::runtime_error("a scene point went behind a camera");
  return p.pixel;
}

// What the tracker and the stereo translation would give for the plant's current pose.
void observe(const testing::KinematicPlant& plant, int point_count, Feeder& feeder, const std::string& status) {
  using vision::CameraSide;
  feeder.left_grasp = grasp_at(seen(plant, 0, CameraSide::left), seen(plant, 1, CameraSide::left));
  feeder.right_grasp = grasp_at(seen(plant, 0, CameraSide::right), seen(plant, 1, CameraSide::right));
  std::vector<cv::Point2d> left, right;
  for (int i = 2; i < point_count; ++i) {
    const vision::Pixel l = seen(plant, i, CameraSide::left), r = seen(plant, i, CameraSide::right);
    left.emplace_back(l.u_px, l.v_px);
    right.emplace_back(r.u_px, r.v_px);
  }
  feeder.left_object = object_with(left);
  feeder.right_object = object_with(right);
  feeder.tracking_status = status;
}

struct LoopResult {
  int cycles = 0;             // until converged was raised (or all of them)
  int converged_signals = 0;  // over the whole run
  int other_signals = 0;
  double initial_error_px = 0.0;
  double error_after_10_px = 0.0;
  double final_error_px = 0.0;  // from the target grasp points, after the last motion
  int target_computations = 0;
  bool decreasing = true;  // the error fell by 10 % or more over each 10 cycles before convergence
};

LoopResult run(int dof, double angle_deg, const Eigen::Vector3d& origin, int max_cycles, int extra_cycles_after) {
  const vision::StereoCalibration truth = testing::sim_calibration();
  const Scene s = scene(truth, angle_deg, origin);
  testing::KinematicPlant plant(truth, s.world, vision::RigidTransform());
  const int points = static_cast<int>(s.world.size());
  Rig rig(
      {{"generator", "control.target_generator", {{"landmark", landmark_file("closed_loop_" + std::to_string(dof))}}},
       {"servo",
        "control.visual_servo",
        {{"dof", std::to_string(dof)}, {"gain", "2.5"}, {"converged_error_px", "0.1"}, {"converged_cycles", "3"}}}},
      kEdges);
  LoopResult r;
  double last_error = 0.0;
  int converged_at = -1;
  for (int cycle = 0; cycle < max_cycles; ++cycle) {
    observe(plant, points, rig.feed(), cycle == 0 ? "new: searched" : "tracked: translated");
    rig.cycle();
    const GraspTarget* target = rig.out<GraspTarget>("generator", "target");
    REQUIRE(target);
    REQUIRE(target->servo.feasible);
    r.target_computations = static_cast<int>(target->computation);
    const double* error = rig.out<double>("servo", "max_error_px");
    REQUIRE(error);
    if (cycle == 0) r.initial_error_px = *error;
    if (cycle == 10) r.error_after_10_px = *error;
    // The largest point error need not fall every cycle (one point may drift while the others
    // close in); over ten cycles it does, by a tenth at least, until convergence.
    if (cycle % 10 == 0 && converged_at < 0) {
      if (cycle > 0 && !(*error < 0.9 * last_error)) r.decreasing = false;
      last_error = *error;
    }
    for (const std::string& signal : rig.signals()) {
      if (signal.rfind("converged:", 0) == 0) {
        ++r.converged_signals;
        if (converged_at < 0) converged_at = cycle;
      } else {
        ++r.other_signals;
      }
    }
    const std::vector<double>* v = rig.out<std::vector<double>>("servo", "velocity");
    REQUIRE(v);
    REQUIRE(v->size() == 6);
    Twist command;
    for (int i = 0; i < 6; ++i) command(i) = (*v)[static_cast<std::size_t>(i)];
    plant.apply(command, kPeriodS);
    if (converged_at >= 0 && cycle >= converged_at + extra_cycles_after) break;
  }
  r.cycles = converged_at < 0 ? max_cycles : converged_at + 1;
  // The final error, measured on the plant against the generator's target points.
  const std::vector<double>& left = *rig.out<std::vector<double>>("generator", "left_points");
  const std::vector<double>& right = *rig.out<std::vector<double>>("generator", "right_points");
  for (int i = 0; i < 2; ++i) {
    const auto k = static_cast<std::size_t>(2 * i);
    const vision::Pixel l = seen(plant, i, vision::CameraSide::left), q = seen(plant, i, vision::CameraSide::right);
    r.final_error_px = std::max({r.final_error_px, std::hypot(l.u_px - left[k], l.v_px - left[k + 1]),
                                 std::hypot(q.u_px - right[k], q.v_px - right[k + 1])});
  }
  return r;
}

}  // namespace

TEST_CASE("the loop through the target generator and the visual servo converges on a kinematic plant",
          "[closed_loop]") {
  const int dof = GENERATE(4, 6);
  struct Start {
    double angle_deg;
    Eigen::Vector3d origin_left_m;
  };
  const Start start = GENERATE(Start{30.0, {0.02, 0.0, 0.3}}, Start{160.0, {-0.01, 0.04, 0.26}},
                               Start{-160.0, {0.0, 0.03, 0.32}}, Start{45.0, {0.03, -0.02, 0.28}});
  INFO(dof << " d.o.f., object turned " << start.angle_deg << " deg at (" << start.origin_left_m.transpose() << ") m");
  // 20 more cycles after convergence: the signal is not raised again.
  const LoopResult r = run(dof, start.angle_deg, start.origin_left_m, 400, 20);
  std::printf(
      "closed loop through the components, %d dof, object at %.0f deg, (%.2f, %.2f, %.2f) m: initial error "
      "%.1f px, after 10 cycles %.1f px, converged after %d cycles, final error %.3f px\n",
      dof, start.angle_deg, start.origin_left_m.x(), start.origin_left_m.y(), start.origin_left_m.z(),
      r.initial_error_px, r.error_after_10_px, r.cycles, r.final_error_px);
  CHECK(r.initial_error_px > 50.0);
  CHECK(r.error_after_10_px < r.initial_error_px);
  CHECK(r.decreasing);
  CHECK(r.cycles < 200);
  CHECK(r.converged_signals == 1);
  CHECK(r.other_signals == 0);
  CHECK(r.final_error_px < 0.1);
  CHECK(r.target_computations == 1);  // computed for the new grasp, then held
}
