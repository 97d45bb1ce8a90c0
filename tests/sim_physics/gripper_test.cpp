// The parallel-jaw gripper (floating, no arm): width commands, and closing on a box off-centre
// ends with both inner faces touching it, the object centred and the force limited.
#include <catch2/catch.hpp>

#include "physics_fixture.hpp"

using namespace agarre::sim;

TEST_CASE("the gripper moves to a width and opens within its limits", "[gripper]") {
  auto world = test::make_world(RobotMode::floating_gripper);
  world->move_gripper_to(0.04, 10.0);
  world->step(1.0);
  GripperState g = world->gripper_state();
  CHECK(g.width_m == Approx(0.04).margin(5e-4));
  CHECK(g.finger_position_m[0] == Approx(g.finger_position_m[1]).margin(1e-4));
  world->open_gripper();
  world->step(1.0);
  g = world->gripper_state();
  CHECK(g.width_m == Approx(0.1).margin(1e-3));
  CHECK(g.width_m <= g.max_width_m + 1e-3);
  CHECK(g.object_between == -1);
}

TEST_CASE("closing on an off-centre box: both fingers touch it and it is centred", "[gripper]") {
  const double offset = 0.012;  // the box centre is 12 mm off the tcp along X_e
  auto world = test::make_world(RobotMode::floating_gripper, RobotSpec::tool_down(Eigen::Vector3d(0.5, 0.0, 0.004)));
  const int box = test::add_settled(*world, test::box_object(0.04, 0.03, 0.02, 0.5 + offset, 0.0));
  world->close_gripper(6.0);
  world->step(1.0);
  const GripperState g = world->gripper_state();
  INFO("width " << g.width_m << ", forces " << g.fingers[0].inner_face_force_n << " " << g.fingers[1].inner_face_force_n);
  CHECK(g.object_between == box);
  CHECK(g.fingers[0].touched_object == box);
  CHECK(g.fingers[1].touched_object == box);
  CHECK_FALSE(g.fingers[0].points_world.empty());
  CHECK(g.width_m == Approx(0.04).margin(0.0015));
  CHECK(g.fingers[0].inner_face_force_n == Approx(6.0).margin(2.0));
  CHECK(g.fingers[1].inner_face_force_n == Approx(6.0).margin(2.0));
  const Eigen::Vector3d in_e = world->tcp_pose().inverse() * world->object_pose(box).translation();
  INFO("box centre in e: " << in_e.transpose());
  CHECK(std::abs(in_e.x()) < 0.001);  // pushed to the centre
}
