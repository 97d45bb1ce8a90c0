# Integration tests of the simulated world (sim/world, issue 7): a world built from a scene
# written in the test renders a known object where the analytic projection of its outline lies
# (within 1 px), the same scene and seed give bit-identical images and trajectories and another
# seed does not, the floating gripper follows a commanded screw, and scene-file errors come
# back from load_scene_file / SimWorld::build with file:line.
if(NOT TARGET agarre::sim_world)
  return()
endif()
add_executable(agarre_sim_world_tests
  world_fixture.cpp
  projection_test.cpp
  determinism_test.cpp
  screw_test.cpp
  scene_errors_test.cpp
)
target_link_libraries(agarre_sim_world_tests PRIVATE agarre::sim_world agarre_test_support opencv_imgproc)
agarre_set_warnings(agarre_sim_world_tests)
catch_discover_tests(agarre_sim_world_tests TEST_PREFIX "sim world: " PROPERTIES LABELS render ${AGARRE_GL_TEST_PROPERTIES})
