// Two worlds built from the same inputs step through bit-identical trajectories (issue 7).
#include <catch2/catch.hpp>
#include <cstring>

#include "physics_fixture.hpp"

using namespace agarre::sim;

namespace {

std::vector<double> trajectory(RobotMode mode) {
  auto world = test::make_world(mode);
  std::string error;
  world->add_object(test::box_object(0.05, 0.03, 0.02, 0.5, 0.0, 0.3), &error);
  world->add_object(test::disk_object(0.03, 0.01, 0.45, 0.12), &error);
  std::vector<double> samples;
  EndEffectorScrew screw;
  for (int i = 0; i < 60; ++i) {
    screw.linear_m_s = Eigen::Vector3d(0.02 * std::sin(i * 0.3), 0.03 * std::cos(i * 0.2), i < 30 ? 0.1 : -0.1);
    screw.angular_rad_s = Eigen::Vector3d(0.0, 0.0, 0.2 * std::sin(i * 0.1));
    world->command_screw(screw);
    if (i == 40) world->close_gripper(5.0);
    world->step(1.0 / 25.0);
    const Eigen::Isometry3d tcp = world->tcp_pose();
    samples.insert(samples.end(), tcp.data(), tcp.data() + 16);
    for (int o = 0; o < world->object_count(); ++o) {
      const Eigen::Isometry3d p = world->object_pose(o);
      samples.insert(samples.end(), p.data(), p.data() + 16);
    }
    samples.push_back(world->gripper_state().width_m);
  }
  return samples;
}

}  // namespace

TEST_CASE("the same inputs give bit-identical trajectories", "[determinism]") {
  const auto mode = GENERATE(RobotMode::arm, RobotMode::floating_gripper);
  const std::vector<double> a = trajectory(mode);
  const std::vector<double> b = trajectory(mode);
  REQUIRE(a.size() == b.size());
  CHECK(std::memcmp(a.data(), b.data(), a.size() * sizeof(double)) == 0);
}
