# Tests of the physics of the simulation (sim/physics, thesis §1.2.1, §6.6): the URDF reader,
# the KDL/Bullet Jacobian cross-check, the arm following screws and stopping at its limits, the
# gripper, scripted grasps with the arm and the floating gripper, and determinism.
add_executable(agarre_sim_physics_tests
  physics_fixture.cpp
  robot_description_test.cpp
  kinematics_test.cpp
  arm_control_test.cpp
  gripper_test.cpp
  scripted_grasp_test.cpp
  determinism_test.cpp
)
target_link_libraries(agarre_sim_physics_tests PRIVATE agarre_catch_main agarre::sim_physics Catch2::Catch2)
# The arm's URDF folder (sim/robots, an absolute path): only on the file that reads it
# (cmake/AgarrePathDefinitions.cmake).
agarre_path_definitions(agarre_sim_physics_tests SOURCES physics_fixture.cpp
  DEFINITIONS AGARRE_SIM_ROBOTS_DIR="${AGARRE_SIM_DIR}/robots")
agarre_set_warnings(agarre_sim_physics_tests)
catch_discover_tests(agarre_sim_physics_tests TEST_PREFIX "sim physics: ")

# The scripted grasp over the whole object library is in tests/sim_library_grasp (it takes its
# grasp points from the grasp package's search).
