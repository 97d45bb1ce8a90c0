# The scripted grasp over the whole object library with grasp points from the thesis's grasp
# search (§5.2, algorithm 5.1) on each object's true outline (issue 7's "done when"): needs the
# grasp package besides the sim.
if(TARGET agarre::grasp_search AND TARGET agarre::sim_geometry)
  add_executable(agarre_sim_library_grasp_tests
    library_thesis_grasp_test.cpp
    ${PROJECT_SOURCE_DIR}/tests/sim_physics/physics_fixture.cpp)
  target_include_directories(agarre_sim_library_grasp_tests PRIVATE ${PROJECT_SOURCE_DIR}/tests/sim_physics)
  target_link_libraries(agarre_sim_library_grasp_tests PRIVATE agarre_catch_main
    agarre::sim_physics agarre::sim_geometry agarre::sim_world agarre::grasp_search agarre::vision_perception Catch2::Catch2)
  # The simulation's source folder (the object library) and the arm's URDF folder (sim/robots),
  # absolute paths: each only on the file that uses it (cmake/AgarrePathDefinitions.cmake).
  agarre_path_definitions(agarre_sim_library_grasp_tests SOURCES library_thesis_grasp_test.cpp
    DEFINITIONS AGARRE_SIM_DIR_FOR_TESTS="${AGARRE_SIM_DIR}")
  agarre_path_definitions(agarre_sim_library_grasp_tests SOURCES ${PROJECT_SOURCE_DIR}/tests/sim_physics/physics_fixture.cpp
    DEFINITIONS AGARRE_SIM_ROBOTS_DIR="${AGARRE_SIM_DIR}/robots")
  agarre_set_warnings(agarre_sim_library_grasp_tests)
  catch_discover_tests(agarre_sim_library_grasp_tests TEST_PREFIX "sim library grasp: ")
endif()
