# The Bullet world of the simulation (thesis §1.2.1, §6.6): table, extruded objects, the URDF arm
# (urdfdom -> btMultiBody, velocity motors), its kinematics (Orocos KDL), resolved-rate control,
# the parallel-jaw gripper with contact sensing, the floating-gripper mode and a scripted grasp.
# Bullet in double precision (bullet-float64: BT_USE_DOUBLE_PRECISION comes with its cflags).
pkg_check_modules(BULLET64 REQUIRED IMPORTED_TARGET bullet-float64)
pkg_check_modules(URDFDOM REQUIRED IMPORTED_TARGET urdfdom)
pkg_check_modules(OROCOS_KDL REQUIRED IMPORTED_TARGET orocos-kdl)

agarre_add_algorithm_library(agarre_sim_physics ALIAS sim_physics
  SOURCES
  src/robot_description.cpp
  src/arm_kinematics.cpp
  src/resolved_rate.cpp
  src/rigid_object.cpp
  src/multibody_builder.cpp
  src/world.cpp
  src/robot.cpp
  src/gripper.cpp
  src/contacts.cpp
  src/scripted_grasp.cpp
  PUBLIC Eigen3::Eigen
  PRIVATE PkgConfig::BULLET64 PkgConfig::URDFDOM PkgConfig::OROCOS_KDL)
# ConvexPiece (sim/geometry/include/agarre/sim/polygon.hpp) is header-only.
target_include_directories(agarre_sim_physics PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/../geometry/include>)
# The arm's URDF folder (sim/robots) is not a definition of this library: the tests and the
# benchmark that read the URDF from the source tree give AGARRE_SIM_ROBOTS_DIR to the one file
# that uses it (tests/sim_physics, tests/sim_library_grasp, bench/sim; an absolute path on every
# consumer's TUs would make them all miss the compiler cache in another clone,
# cmake/AgarrePathDefinitions.cmake).
