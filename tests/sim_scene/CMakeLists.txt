# Tests of the scene file and its random variation (sim/scene).
add_executable(agarre_sim_scene_tests scene_file_test.cpp scene_variation_test.cpp)
target_link_libraries(agarre_sim_scene_tests PRIVATE agarre::sim_scene agarre_test_support)
# This folder's data/ (an absolute path): only on the file that reads it
# (cmake/AgarrePathDefinitions.cmake).
agarre_path_definitions(agarre_sim_scene_tests SOURCES scene_file_test.cpp
  DEFINITIONS AGARRE_SIM_SCENE_TEST_DATA="${CMAKE_CURRENT_SOURCE_DIR}/data")
agarre_set_warnings(agarre_sim_scene_tests)
catch_discover_tests(agarre_sim_scene_tests TEST_PREFIX "sim scene: ")
