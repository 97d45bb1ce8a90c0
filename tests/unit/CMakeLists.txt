add_executable(agarre_unit_tests
  parameters_test.cpp
  ports_test.cpp
  component_test.cpp
  executor_test.cpp
  composite_test.cpp
  task_variants_test.cpp
  recording_test.cpp
  cli_test.cpp
  plugin_folder_test.cpp
)
target_link_libraries(agarre_unit_tests PRIVATE agarre_test_support nlohmann_json::nlohmann_json)
# The agarre command of this build (an absolute path): only on the file that runs it
# (cmake/AgarrePathDefinitions.cmake).
agarre_path_definitions(agarre_unit_tests SOURCES cli_test.cpp DEFINITIONS AGARRE_CLI_PATH="$<TARGET_FILE:agarre>")
agarre_set_warnings(agarre_unit_tests)
add_dependencies(agarre_unit_tests agarre agarre_demo agarre_core)
catch_discover_tests(agarre_unit_tests TEST_PREFIX "unit: ")
