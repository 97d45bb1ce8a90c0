// KDL's kinematics (from the URDF) against Bullet's multibody built from the same URDF: the tcp
// pose and the Jacobian (btMultiBody::fillConstraintJacobianMultiDof) agree to round-off.
#include <catch2/catch.hpp>

#include "physics_fixture.hpp"

using namespace agarre::sim;

TEST_CASE("the KDL Jacobian and tcp pose match Bullet's at many configurations", "[kinematics]") {
  auto world = test::make_world(RobotMode::arm);
  const Jacobian start = world->bullet_tcp_jacobian();
  REQUIRE(start.cols() == 6);
  std::srand(7);
  double worst_jacobian = 0.0, worst_position = 0.0;
  for (int trial = 0; trial < 12; ++trial) {
    const Eigen::VectorXd velocities = Eigen::VectorXd::Random(6) * 0.8;
    world->command_joint_velocities(velocities);
    world->step(0.1);
    const Jacobian bullet = world->bullet_tcp_jacobian();
    const Jacobian kdl = world->kdl_tcp_jacobian();
    worst_jacobian = std::max(worst_jacobian, (bullet - kdl).cwiseAbs().maxCoeff());
    worst_position = std::max(worst_position, (world->tcp_pose().translation() - world->kdl_tcp_pose().translation()).norm());
    CHECK((world->tcp_pose().linear() - world->kdl_tcp_pose().linear()).cwiseAbs().maxCoeff() < 1e-12);
  }
  INFO("worst Jacobian difference " << worst_jacobian << ", worst tcp position difference " << worst_position);
  CHECK(worst_jacobian < 1e-12);
  CHECK(worst_position < 1e-12);
}

TEST_CASE("the tcp reaches the workspace pointing down", "[kinematics]") {
  // The grasping workspace at every corner up to 0.2 m; 0.5 m above its centre.
  const std::vector<Eigen::Vector3d> corners = {
      {0.3, -0.25, 0.02}, {0.3, 0.25, 0.02}, {0.7, -0.25, 0.02}, {0.7, 0.25, 0.02}, {0.3, -0.25, 0.2},
      {0.3, 0.25, 0.2},   {0.7, -0.25, 0.2}, {0.7, 0.25, 0.2},   {0.5, 0.0, 0.5},   {0.3, 0.25, 0.5}};
  for (const Eigen::Vector3d& p : corners) {
    {
      {
        const double x = p.x(), y = p.y(), z = p.z();
        std::string error;
        auto world = PhysicsWorld::create(PhysicsSettings{}, &error);
        RobotSpec spec;
        spec.urdf_path = test::arm_urdf();
        spec.initial_tcp_pose = RobotSpec::tool_down(Eigen::Vector3d(x, y, z));
        const bool loaded = world->load_robot(spec, &error);
        INFO(x << " " << y << " " << z << ": " << error);
        CHECK(loaded);
        if (loaded) CHECK((world->tcp_pose().translation() - Eigen::Vector3d(x, y, z)).norm() < 1e-6);
      }
    }
  }
}
