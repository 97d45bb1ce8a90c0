# Tests of the mission package (issue 8): its motion library, its components through the
# contract kit, and short missions in the simulator (floating gripper; the arm) checked with the
# ground truth. Built when the mission plugin is.
if(NOT TARGET agarre_mission)
  return()
endif()

add_executable(agarre_mission_tests motion_test.cpp final_close_test.cpp stillness_test.cpp)
target_link_libraries(agarre_mission_tests PRIVATE agarre_test_support agarre::mission_motion Catch2::Catch2)
add_dependencies(agarre_mission_tests agarre_mission)  # the final close's refusal loads the plugin
agarre_set_warnings(agarre_mission_tests)
catch_discover_tests(agarre_mission_tests TEST_PREFIX "mission: ")

# Whole missions through the agarre command (about 15 to 30 s each: rendering and the approach).
add_executable(agarre_mission_run_tests mission_run_test.cpp)
target_link_libraries(agarre_mission_run_tests PRIVATE agarre_test_support nlohmann_json::nlohmann_json Catch2::Catch2)
# The agarre command of this build (an absolute path): only on the file that runs it
# (cmake/AgarrePathDefinitions.cmake); the source tree comes from agarre::test::source_dir().
agarre_path_definitions(agarre_mission_run_tests SOURCES mission_run_test.cpp
  DEFINITIONS AGARRE_CLI_PATH="$<TARGET_FILE:agarre>")
agarre_set_warnings(agarre_mission_run_tests)
add_dependencies(agarre_mission_run_tests agarre agarre_mission agarre_sim agarre_sequencing agarre_control agarre_tracking)
catch_discover_tests(agarre_mission_run_tests TEST_PREFIX "mission run: " PROPERTIES LABELS "mission_integration" TIMEOUT 300 ${AGARRE_GL_TEST_PROPERTIES})

# Every task and behavior file of the tree validated against the plugins (a few seconds).
add_executable(agarre_task_files_tests task_files_test.cpp)
target_link_libraries(agarre_task_files_tests PRIVATE agarre_test_support Catch2::Catch2)
agarre_path_definitions(agarre_task_files_tests SOURCES task_files_test.cpp
  DEFINITIONS AGARRE_CLI_PATH="$<TARGET_FILE:agarre>")
agarre_set_warnings(agarre_task_files_tests)
foreach(plugin agarre agarre_core agarre_demo agarre_vision agarre_grasp agarre_tracking agarre_control agarre_sequencing
               agarre_mission agarre_baseline agarre_sim)
  if(TARGET ${plugin})
    add_dependencies(agarre_task_files_tests ${plugin})
  endif()
endforeach()
catch_discover_tests(agarre_task_files_tests TEST_PREFIX "tasks: " PROPERTIES TIMEOUT 300 ${AGARRE_GL_TEST_PROPERTIES})

agarre_add_contract_test(agarre_mission SET mission.csv_log.file=${CMAKE_CURRENT_BINARY_DIR}/contract_series.csv)
