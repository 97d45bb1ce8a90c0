# The scripted grasp over the whole object library with grasp points from the thesis's grasp
# search (§5.2, algorithm 5.1) on each object's true outline (issue 7's "done when"): needs the
# grasp package besides the sim. The trial harness (search on the true outline, scripted grasp)
# is bench/grasp_trials's library, shared with agarre-grasp-trials (added by tests/grasp_trials).
if(TARGET agarre::grasp_trials)
  add_executable(agarre_sim_library_grasp_tests library_thesis_grasp_test.cpp)
  target_link_libraries(agarre_sim_library_grasp_tests PRIVATE agarre_catch_main agarre::grasp_trials Catch2::Catch2)
  # The simulation's source folder (the object library and the arm's URDF), an absolute path:
  # only on the file that uses it (cmake/AgarrePathDefinitions.cmake).
  agarre_path_definitions(agarre_sim_library_grasp_tests SOURCES library_thesis_grasp_test.cpp
    DEFINITIONS AGARRE_SIM_DIR_FOR_TESTS="${AGARRE_SIM_DIR}")
  agarre_set_warnings(agarre_sim_library_grasp_tests)
  catch_discover_tests(agarre_sim_library_grasp_tests TEST_PREFIX "sim library grasp: ")
endif()
