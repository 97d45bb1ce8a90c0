# Tests of the offscreen renderer (sim/render): backends, projection against vision::project,
# outline, depth and mask of known objects, determinism, threads, the sensor model.
# Catch2's shared main (agarre_catch_main), not the framework: the library has no framework
# dependency and neither have its tests.
add_executable(agarre_sim_render_tests
  test_meshes.cpp
  test_scene.cpp
  backend_test.cpp
  projection_test.cpp
  outline_test.cpp
  renderer_test.cpp
  sensor_model_test.cpp
)
target_link_libraries(agarre_sim_render_tests PRIVATE agarre_catch_main agarre::sim_render Catch2::Catch2 Threads::Threads)
# The simulated stereo head's calibration file (an absolute path): only on the file that reads it
# (cmake/AgarrePathDefinitions.cmake).
agarre_path_definitions(agarre_sim_render_tests SOURCES test_scene.cpp
  DEFINITIONS SIM_RENDER_STEREO_HEAD="${AGARRE_SIM_STEREO_HEAD_CALIBRATION}")
agarre_set_warnings(agarre_sim_render_tests)
catch_discover_tests(agarre_sim_render_tests TEST_PREFIX "sim render: " PROPERTIES LABELS render ${AGARRE_GL_TEST_PROPERTIES})
