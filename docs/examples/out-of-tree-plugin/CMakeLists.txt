# An agarre plugin built out of tree, against an installed agarre:
#   cmake -S . -B build -DCMAKE_PREFIX_PATH=/path/to/agarre/prefix && cmake --build build
cmake_minimum_required(VERSION 3.25)
project(shaping_plugin VERSION 1.0.0 LANGUAGES CXX)

find_package(agarre 0.1 REQUIRED)

# The plugin lands in <build>/plugins: point AGARRE_PLUGIN_PATH there to use it before
# installing it. `cmake --install` puts it in <prefix>/lib/agarre/plugins.
agarre_add_plugin(shaping
  SOURCES src/deadband.cpp src/saturation.cpp src/plugin.cpp
  OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/plugins)
target_compile_options(shaping PRIVATE -Wall -Wextra -Wpedantic -Wshadow)

include(CTest)
if(BUILD_TESTING)
  # Conformance tests from agarre's contract kit, for every component of the library.
  agarre_add_contract_test(shaping)
  # The example task must load and type-check against the installed demo plugin and ours.
  add_test(NAME shaped_command_task_valid
           COMMAND ${AGARRE_EXECUTABLE} validate ${CMAKE_CURRENT_SOURCE_DIR}/tasks/shaped_command.xml)
  set_tests_properties(shaped_command_task_valid PROPERTIES
    ENVIRONMENT AGARRE_PLUGIN_PATH=${CMAKE_BINARY_DIR}/plugins)
endif()

install(DIRECTORY tasks/ DESTINATION share/shaping/tasks)
