// The arm under resolved-rate control (thesis §6.6): it follows a commanded screw, and driven
// into a joint limit it stops there, finite and bounded.
#include <catch2/catch.hpp>

#include "physics_fixture.hpp"

using namespace agarre::sim;

namespace {

// Mean and worst tracking error (norm of the difference, m/s or rad/s) over `duration_s`,
// skipping the first 0.1 s of acceleration.
struct Tracking {
  double worst_linear = 0.0, worst_angular = 0.0;
};

Tracking track(PhysicsWorld& world, const EndEffectorScrew& screw, double duration_s) {
  Tracking t;
  world.command_screw(screw);
  world.step(0.1);
  const double end = world.time_s() + duration_s;
  while (world.time_s() < end) {
    world.step_once();
    const Eigen::Matrix<double, 6, 1> v = world.tcp_velocity_in_e();
    Eigen::Vector3d wanted_w = screw.angular_rad_s;
    if (screw.four_dof) wanted_w.head<2>().setZero();
    t.worst_linear = std::max(t.worst_linear, (v.head<3>() - screw.linear_m_s).norm());
    t.worst_angular = std::max(t.worst_angular, (v.tail<3>() - wanted_w).norm());
  }
  return t;
}

}  // namespace

TEST_CASE("the arm follows commanded screws in the end-effector frame", "[arm]") {
  auto world = test::make_world(RobotMode::arm);
  world->step(0.2);
  const Eigen::Isometry3d start = world->tcp_pose();

  EndEffectorScrew translate;
  translate.linear_m_s = Eigen::Vector3d(0.05, -0.03, 0.04);
  const Tracking a = track(*world, translate, 1.0);
  INFO("translation: worst linear error " << a.worst_linear << " m/s, angular " << a.worst_angular << " rad/s");
  CHECK(a.worst_linear < 5e-4);  // 1 % of the 5 cm/s command
  CHECK(a.worst_angular < 1e-3);
  CHECK_FALSE(world->last_resolved_rate().saturated());

  EndEffectorScrew twist;
  twist.linear_m_s = Eigen::Vector3d(0.0, 0.02, 0.0);
  twist.angular_rad_s = Eigen::Vector3d(0.1, -0.1, 0.3);
  const Tracking b = track(*world, twist, 1.0);
  INFO("6-d.o.f.: worst linear error " << b.worst_linear << " m/s, angular " << b.worst_angular << " rad/s");
  CHECK(b.worst_linear < 5e-4);
  CHECK(b.worst_angular < 1e-3);

  EndEffectorScrew four;
  four.four_dof = true;
  four.linear_m_s = Eigen::Vector3d(-0.04, 0.0, -0.02);
  four.angular_rad_s = Eigen::Vector3d(0.5, 0.5, -0.3);  // wx, wy ignored
  const Eigen::Vector3d axis = world->tcp_pose().linear().col(2);
  const Tracking c = track(*world, four, 1.0);
  INFO("4-d.o.f.: worst linear error " << c.worst_linear << " m/s, angular " << c.worst_angular << " rad/s");
  CHECK(c.worst_linear < 5e-4);
  CHECK(c.worst_angular < 1e-3);
  CHECK(world->tcp_pose().linear().col(2).dot(axis) > std::cos(0.2 * 3.14159 / 180.0));  // Z_e held
  CHECK((world->tcp_pose().translation() - start.translation()).norm() > 0.02);
}

TEST_CASE("driven into a joint limit, the arm stops there without exploding", "[arm]") {
  auto world = test::make_world(RobotMode::arm);
  const JointState s0 = world->joint_state();

  SECTION("through the resolved rate: rotating about Z_e until wrist_3 reaches its stop") {
    EndEffectorScrew spin;
    spin.angular_rad_s = Eigen::Vector3d(0.0, 0.0, 2.0);
    world->command_screw(spin);
    world->step(9.0);  // 2 rad/s for 9 s is more than the 4π to the limit
    const JointState s = world->joint_state();
    INFO("wrist_3 at " << s.position(5) << " rad, limits " << s.lower(5) << " " << s.upper(5));
    CHECK((world->last_resolved_rate().limited() || world->last_resolved_rate().saturated()));
    CHECK(s.position.allFinite());
    CHECK(s.position(5) > s.upper(5) - 0.05);  // at the stop
    CHECK(((s.position - s.upper).array() < 0.01).all());
    CHECK(((s.lower - s.position).array() < 0.01).all());
    CHECK((s.velocity.cwiseAbs().array() <= s.velocity_limit.array() * 1.01).all());
    world->command_screw(EndEffectorScrew{});
    world->step(0.5);
    CHECK(world->joint_state().velocity.cwiseAbs().maxCoeff() < 1e-3);
  }
  SECTION("joint velocities straight into the elbow's hard limit") {
    Eigen::VectorXd v = Eigen::VectorXd::Zero(6);
    v(2) = 1.5;
    world->command_joint_velocities(v);
    world->step(4.0);
    const JointState s = world->joint_state();
    INFO("elbow at " << s.position(2) << " rad, upper limit " << s.upper(2));
    CHECK(s.position.allFinite());
    CHECK(std::abs(s.position(2) - s.upper(2)) < 0.02);
    CHECK(s.velocity.cwiseAbs().maxCoeff() < 0.1);
    CHECK((s.position - s0.position).cwiseAbs().maxCoeff() < 2.0);
  }
}
