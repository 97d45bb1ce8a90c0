#include "physics_fixture.hpp"

#include <catch2/catch.hpp>
#include <cmath>

namespace agarre::sim::test {

std::string arm_urdf() { return AGARRE_SIM_ROBOTS_DIR "/agarre_arm.urdf"; }

std::unique_ptr<PhysicsWorld> make_world(RobotMode mode, const Eigen::Isometry3d& initial_tcp) {
  std::string error;
  auto world = PhysicsWorld::create(PhysicsSettings{}, &error);
  REQUIRE(world);
  RobotSpec spec;
  spec.urdf_path = arm_urdf();
  spec.mode = mode;
  spec.initial_tcp_pose = initial_tcp;
  const bool loaded = world->load_robot(spec, &error);
  INFO(error);
  REQUIRE(loaded);
  return world;
}

std::unique_ptr<PhysicsWorld> make_world(RobotMode mode) {
  return make_world(mode, RobotSpec::tool_down(Eigen::Vector3d(0.5, 0.0, 0.25)));
}

namespace {

RigidObjectSpec placed(RigidObjectSpec spec, double x, double y, double yaw) {
  spec.pose = Eigen::Isometry3d::Identity();
  spec.pose.translate(Eigen::Vector3d(x, y, 0.0));
  spec.pose.rotate(Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()));
  set_uniform_mass_properties(&spec, 700.0);
  return spec;
}

ConvexPiece rectangle(double x0, double y0, double x1, double y1) {
  return ConvexPiece{{{x0, y0}, {x1, y0}, {x1, y1}, {x0, y1}}};
}

}  // namespace

RigidObjectSpec box_object(double length_m, double width_m, double thickness_m, double x, double y, double yaw) {
  RigidObjectSpec spec;
  spec.name = "box";
  spec.thickness_m = thickness_m;
  spec.pieces = {rectangle(-length_m / 2, -width_m / 2, length_m / 2, width_m / 2)};
  return placed(spec, x, y, yaw);
}

RigidObjectSpec disk_object(double radius_m, double thickness_m, double x, double y) {
  RigidObjectSpec spec;
  spec.name = "disk";
  spec.thickness_m = thickness_m;
  ConvexPiece piece;
  for (int i = 0; i < 32; ++i) {
    const double a = 2.0 * 3.14159265358979323846 * i / 32.0;
    piece.vertices.emplace_back(radius_m * std::cos(a), radius_m * std::sin(a));
  }
  spec.pieces = {piece};
  return placed(spec, x, y, 0.0);
}

RigidObjectSpec l_object(double x, double y, double yaw) {
  RigidObjectSpec spec;
  spec.name = "L";
  spec.thickness_m = 0.015;
  // Two convex pieces: the long arm along x and the short one up y, sharing no area.
  spec.pieces = {rectangle(-0.04, -0.01, 0.04, 0.01), rectangle(-0.04, 0.01, -0.02, 0.05)};
  return placed(spec, x, y, yaw);
}

int add_settled(PhysicsWorld& world, const RigidObjectSpec& spec) {
  std::string error;
  const int index = world.add_object(spec, &error);
  INFO(error);
  REQUIRE(index >= 0);
  world.step(0.3);
  return index;
}

}  // namespace agarre::sim::test
