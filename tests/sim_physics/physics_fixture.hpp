// Worlds and objects shared by the physics tests: the arm or the floating gripper beside a box,
// a disk or an L shape built from convex pieces.
#pragma once

#include <memory>
#include <string>

#include "agarre/sim/physics_world.hpp"
#include "agarre/sim/scripted_grasp.hpp"

namespace agarre::sim::test {

std::string arm_urdf();  // sim/robots/agarre_arm.urdf
std::unique_ptr<PhysicsWorld> make_world(RobotMode mode, const Eigen::Isometry3d& initial_tcp);
std::unique_ptr<PhysicsWorld> make_world(RobotMode mode);

// Objects lying on the table at (x, y) with a yaw, uniform density 700 kg/m³ (wood, ~30-60 g).
RigidObjectSpec box_object(double length_m, double width_m, double thickness_m, double x, double y, double yaw = 0.0);
RigidObjectSpec disk_object(double radius_m, double thickness_m, double x, double y);
RigidObjectSpec l_object(double x, double y, double yaw = 0.0);  // 8 x 6 cm arms, 2 cm wide

// Adds the object, lets it settle, and returns its index.
int add_settled(PhysicsWorld& world, const RigidObjectSpec& spec);

}  // namespace agarre::sim::test
