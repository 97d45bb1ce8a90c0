# Tests of the grasp trials' pure parts (bench/grasp_trials, issue 24, thesis §7.3): the fit
# recovering known weights from labelled data, the draws and the candidates tried, the choices
# each ranking makes. tests/ is configured before bench/: the trials' folder is added from here
# when tests are built (bench/CMakeLists.txt then skips it); it needs the simulation's physics.
if(TARGET agarre::sim_physics AND TARGET agarre::sim_geometry AND TARGET agarre::sim_world AND NOT TARGET agarre::grasp_trials)
  add_subdirectory(${PROJECT_SOURCE_DIR}/bench/grasp_trials ${PROJECT_BINARY_DIR}/bench/grasp_trials)
endif()
if(TARGET agarre::grasp_trials)
  add_executable(agarre_grasp_trials_tests quality_fit_test.cpp trial_draws_test.cpp)
  target_link_libraries(agarre_grasp_trials_tests PRIVATE agarre_catch_main agarre::grasp_trials Catch2::Catch2)
  agarre_set_warnings(agarre_grasp_trials_tests)
  catch_discover_tests(agarre_grasp_trials_tests TEST_PREFIX "grasp trials: ")
endif()
