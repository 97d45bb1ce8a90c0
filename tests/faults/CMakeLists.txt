# Fault injection (issue 17, docs/reliability.md): test.fault and <splice> on small tasks, the
# executor's step deadline, the expansion limit; the fault campaign's plan and judging; and
# faulty default missions that must end in a safe state.
if(NOT TARGET agarre_test)
  return()
endif()
add_executable(agarre_fault_tests fault_component_test.cpp)
target_link_libraries(agarre_fault_tests PRIVATE agarre_test_support opencv_core Catch2::Catch2)
add_dependencies(agarre_fault_tests agarre_test agarre_demo)
agarre_set_warnings(agarre_fault_tests)
catch_discover_tests(agarre_fault_tests TEST_PREFIX "faults: ")
agarre_add_contract_test(agarre_test)

if(NOT (TARGET agarre_mission AND TARGET agarre::sim_world))
  return()
endif()
if(NOT TARGET agarre::campaign_core)
  add_subdirectory(${PROJECT_SOURCE_DIR}/bench/campaign ${PROJECT_BINARY_DIR}/bench/campaign)
endif()
if(NOT TARGET agarre::fault_campaign_core)
  add_subdirectory(${PROJECT_SOURCE_DIR}/bench/faults ${PROJECT_BINARY_DIR}/bench/faults)
endif()
add_executable(agarre_fault_plan_tests fault_plan_test.cpp)
target_link_libraries(agarre_fault_plan_tests PRIVATE agarre_test_support agarre::fault_campaign_core Catch2::Catch2)
add_dependencies(agarre_fault_plan_tests agarre_mission agarre_sim agarre_sequencing agarre_control agarre_tracking agarre_test)
agarre_set_warnings(agarre_fault_plan_tests)
catch_discover_tests(agarre_fault_plan_tests TEST_PREFIX "faults: ")

# Faulty missions (about 5 to 20 s each): the one that matters most per part of the chain.
#   the arm's command throws while the object is held: the stop keeps holding it;
#   the arm's command turns NaN during the approach: the arm stands still, the mission stops;
#   the tracker hangs: its steps overrun the deadline and the mission stops, naming it;
#   the arm's command becomes absurd (1e6 m/s): the arm refuses it rather than scaling it down.
foreach(case "lift;arm command;throw" "approach;arm command;nan" "approach;tracker;hang" "approach;arm command;absurd")
  list(GET case 0 moment)
  list(GET case 1 point)
  list(GET case 2 kind)
  string(REPLACE " " "_" slug "${moment}-${point}-${kind}")
  add_test(NAME "faults: mission ${moment}, ${point}, ${kind}: a safe stop"
    COMMAND agarre-fault-campaign --moments ${moment} --points "${point}" --kinds ${kind} --out ${CMAKE_CURRENT_BINARY_DIR}/runs/${slug}
    WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
  set_tests_properties("faults: mission ${moment}, ${point}, ${kind}: a safe stop" PROPERTIES
    LABELS "mission_integration" TIMEOUT 300 ${AGARRE_GL_TEST_PROPERTIES})
endforeach()

# Crash safety (a mission killed with SIGKILL; a disk that fills): about 10 s.
add_executable(agarre_crash_safety_tests crash_safety_test.cpp)
target_link_libraries(agarre_crash_safety_tests PRIVATE agarre_test_support Catch2::Catch2)
agarre_path_definitions(agarre_crash_safety_tests SOURCES crash_safety_test.cpp DEFINITIONS AGARRE_CLI_PATH="$<TARGET_FILE:agarre>")
add_dependencies(agarre_crash_safety_tests agarre agarre-mission-report agarre_mission agarre_sim agarre_sequencing agarre_control agarre_tracking)
agarre_set_warnings(agarre_crash_safety_tests)
catch_discover_tests(agarre_crash_safety_tests TEST_PREFIX "faults: " PROPERTIES LABELS "mission_integration" TIMEOUT 300 ${AGARRE_GL_TEST_PROPERTIES})
