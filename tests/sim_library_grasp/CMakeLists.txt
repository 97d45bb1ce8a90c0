# The scripted grasp over the whole object library with grasp points from the thesis's grasp
# search (§5.2, algorithm 5.1) on each object's true outline (issue 7's "done when"): needs the
# grasp package besides the sim.
if(TARGET agarre::grasp_search AND TARGET agarre::sim_geometry)
  add_executable(agarre_sim_library_grasp_tests
    library_thesis_grasp_test.cpp
    ${PROJECT_SOURCE_DIR}/tests/sim_physics/physics_fixture.cpp
    ${PROJECT_SOURCE_DIR}/tests/sim_physics/main.cpp)
  target_include_directories(agarre_sim_library_grasp_tests PRIVATE ${PROJECT_SOURCE_DIR}/tests/sim_physics)
  target_link_libraries(agarre_sim_library_grasp_tests PRIVATE
    agarre::sim_physics agarre::sim_geometry agarre::grasp_search agarre::vision_perception Catch2::Catch2)
  target_compile_definitions(agarre_sim_library_grasp_tests PRIVATE AGARRE_SIM_DIR_FOR_TESTS="${AGARRE_SIM_DIR}")
  agarre_set_warnings(agarre_sim_library_grasp_tests)
  catch_discover_tests(agarre_sim_library_grasp_tests TEST_PREFIX "sim library grasp: ")
endif()
