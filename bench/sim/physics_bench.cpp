// Physics step time and real-time factor of the simulation (sim/physics, issue 7): the arm with
// its gripper holding an object, and the floating gripper, at 1/240 s and 150 solver iterations.
#include <benchmark/benchmark.h>

#include "agarre/sim/physics_world.hpp"

namespace {

using namespace agarre::sim;

std::unique_ptr<PhysicsWorld> make(RobotMode mode) {
  std::string error;
  auto world = PhysicsWorld::create(PhysicsSettings{}, &error);
  RobotSpec spec;
  spec.urdf_path = AGARRE_SIM_ROBOTS_DIR "/agarre_arm.urdf";
  spec.mode = mode;
  spec.initial_tcp_pose = RobotSpec::tool_down(Eigen::Vector3d(0.5, 0.0, 0.004));
  if (!world->load_robot(spec, &error)) return nullptr;
  RigidObjectSpec box;
  box.name = "box";
  box.thickness_m = 0.02;
  box.pieces = {ConvexPiece{{{-0.02, -0.015}, {0.02, -0.015}, {0.02, 0.015}, {-0.02, 0.015}}}};
  box.pose.translation() = Eigen::Vector3d(0.5, 0.0, 0.0);
  set_uniform_mass_properties(&box, 700.0);
  world->add_object(box, &error);
  world->close_gripper(6.0);
  world->step(0.5);  // the object is gripped: contacts are active while measuring
  EndEffectorScrew up;
  up.linear_m_s = Eigen::Vector3d(0.0, 0.0, -0.02);  // -Z_e: lifting
  world->command_screw(up);
  return world;
}

void step(benchmark::State& state, RobotMode mode) {
  auto world = make(mode);
  if (!world) {
    state.SkipWithError("cannot load the robot");
    return;
  }
  for (auto _ : state) world->step_once();
  const double dt = world->settings().time_step_s;
  state.counters["real_time_factor"] =
      benchmark::Counter(dt * static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
}

void BM_PhysicsStepArmGripperObject(benchmark::State& state) { step(state, RobotMode::arm); }
void BM_PhysicsStepFloatingGripperObject(benchmark::State& state) { step(state, RobotMode::floating_gripper); }

BENCHMARK(BM_PhysicsStepArmGripperObject)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_PhysicsStepFloatingGripperObject)->Unit(benchmark::kMicrosecond);

}  // namespace

BENCHMARK_MAIN();
