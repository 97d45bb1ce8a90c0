# Sequencer tests (issue 8, thesis §7.3): the grasp-mission machine driven through every
# transition, the <sequencer> binding and its errors, activation masks in the executor, the run
# report, and the arbiter's policies. A fixture plugin (seqtest.script) raises scripted signals.
agarre_add_plugin(fixture_seqtest SOURCES script_component.cpp NO_INSTALL
  OUTPUT_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}/plugins)

add_executable(agarre_sequencer_tests
  machine_test.cpp
  sequencer_run_test.cpp
  binding_errors_test.cpp
  arbiter_test.cpp
  sequencer_support.cpp)
target_link_libraries(agarre_sequencer_tests PRIVATE agarre_test_support agarre::sequencing_mission
  agarre::sequencing_arbitration nlohmann_json::nlohmann_json)
# The fixture plugin's folder and the agarre command of this build (absolute paths): only on the
# files that use them (cmake/AgarrePathDefinitions.cmake).
agarre_path_definitions(agarre_sequencer_tests SOURCES sequencer_support.cpp sequencer_run_test.cpp
  DEFINITIONS SEQTEST_PLUGIN_DIR="${CMAKE_CURRENT_BINARY_DIR}/plugins")
agarre_path_definitions(agarre_sequencer_tests SOURCES sequencer_run_test.cpp
  DEFINITIONS AGARRE_CLI_PATH="$<TARGET_FILE:agarre>")
agarre_set_warnings(agarre_sequencer_tests)
add_dependencies(agarre_sequencer_tests agarre agarre_sequencing fixture_seqtest)
catch_discover_tests(agarre_sequencer_tests TEST_PREFIX "sequencer: ")

# The plugin contract kit on the sequencing package (the arbiter and the sequencer type).
agarre_add_contract_test(agarre_sequencing)
