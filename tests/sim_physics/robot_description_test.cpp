// The URDF reader and the robot loading refuse bad input with a sentence (no crash).
#include <catch2/catch.hpp>

#include "agarre/sim/robot_description.hpp"
#include "physics_fixture.hpp"

using namespace agarre::sim;

TEST_CASE("the arm model reads with its joints, limits and the tcp", "[description]") {
  std::string error;
  const auto robot = load_robot_description(test::arm_urdf(), &error);
  REQUIRE(robot);
  CHECK(robot->links.size() == 12);
  CHECK(robot->joint_index("shoulder_pan") >= 0);
  CHECK(robot->link_index("tcp") >= 0);
  const auto path = robot->joint_path("base_link", "tcp", &error);
  CHECK(path.size() == 9);  // six revolute joints, flange, gripper and tcp mounts
  const auto& finger = robot->joints[static_cast<std::size_t>(robot->joint_index("finger_left_joint"))];
  CHECK(finger.type == JointType::prismatic);
  CHECK(finger.upper == Approx(0.05));
}

TEST_CASE("a missing or broken URDF gives a sentence naming it", "[description]") {
  std::string error;
  CHECK_FALSE(load_robot_description("/nonexistent/robot.urdf", &error));
  CHECK_THAT(error, Catch::Contains("cannot open") && Catch::Contains("/nonexistent/robot.urdf"));

  CHECK_FALSE(parse_robot_description("<robot name='x'><link name='a'>", "broken.urdf", &error));
  CHECK_THAT(error, Catch::Contains("broken.urdf") && Catch::Contains("not a valid URDF"));

  const std::string no_limits =
      "<robot name='r'><link name='a'/><link name='b'><inertial><mass value='1'/>"
      "<inertia ixx='1' ixy='0' ixz='0' iyy='1' iyz='0' izz='1'/></inertial></link>"
      "<joint name='j' type='prismatic'><parent link='a'/><child link='b'/><axis xyz='1 0 0'/>"
      "<limit lower='0' upper='0' effort='0' velocity='0'/></joint></robot>";
  CHECK_FALSE(parse_robot_description(no_limits, "limits.urdf", &error));
  CHECK_THAT(error, Catch::Contains("limits.urdf") && Catch::Contains("joint 'j'"));

  const std::string continuous =
      "<robot name='r'><link name='a'/><link name='b'/>"
      "<joint name='spin' type='continuous'><parent link='a'/><child link='b'/></joint></robot>";
  CHECK_FALSE(parse_robot_description(continuous, "spin.urdf", &error));
  CHECK_THAT(error, Catch::Contains("joint 'spin'") && Catch::Contains("not supported"));
}

TEST_CASE("loading a robot with a bad file or link name fails without a crash", "[description]") {
  std::string error;
  auto world = PhysicsWorld::create(PhysicsSettings{}, &error);
  REQUIRE(world);
  RobotSpec spec;
  spec.urdf_path = "/nonexistent.urdf";
  CHECK_FALSE(world->load_robot(spec, &error));
  CHECK_THAT(error, Catch::Contains("/nonexistent.urdf"));
  spec.urdf_path = test::arm_urdf();
  spec.tcp_link = "tool0";
  CHECK_FALSE(world->load_robot(spec, &error));
  CHECK_THAT(error, Catch::Contains("no link 'tool0'"));
  spec.tcp_link = "tcp";
  spec.initial_tcp_pose = RobotSpec::tool_down(Eigen::Vector3d(2.0, 0.0, 0.2));
  CHECK_FALSE(world->load_robot(spec, &error));
  CHECK_THAT(error, Catch::Contains("out of reach"));
  CHECK_FALSE(world->has_robot());
  world->step(0.1);  // still a usable world

  PhysicsSettings bad;
  bad.collision_margin_m = 0.04;
  CHECK_FALSE(PhysicsWorld::create(bad, &error));
  CHECK_THAT(error, Catch::Contains("collision_margin_m"));
}
