cmake_minimum_required(VERSION 3.25)
project(agarre VERSION 0.1.0 LANGUAGES C CXX
        DESCRIPTION "Behavior-based robot control framework for visual grasp execution")

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

option(AGARRE_BUILD_TESTS "Build the test suite" ON)
option(AGARRE_BUILD_BENCHMARKS "Build the benchmarks" ON)
option(AGARRE_BUILD_FUZZERS "Build libFuzzer targets (needs clang)" OFF)
option(AGARRE_WERROR "Treat warnings in agarre code as errors" OFF)
option(AGARRE_WITH_VISION "Build the vision package (needs OpenCV videoio and highgui)" ON)
option(AGARRE_WITH_GRASP "Build the grasp package (needs the vision package)" ON)
option(AGARRE_WITH_TRACKING "Build the tracking package (grasp translation and tracking; needs the grasp package)" ON)
option(AGARRE_WITH_CONTROL "Build the control package (target generation, visual servoing; needs the vision package)" ON)
option(AGARRE_WITH_SIM "Build the Bullet simulation and its plugin (needs the vision package, Bullet, urdfdom, KDL, EGL/OSMesa)" ON)

include(GNUInstallDirs)
list(APPEND CMAKE_MODULE_PATH ${CMAKE_CURRENT_SOURCE_DIR}/cmake)
include(AgarreWarnings)
include(AgarreBuildTools)
include(AgarrePrecompiledHeaders)

# Every plugin lands in one folder of the build tree so that the build tree is a
# working search path (`agarre run` from the build tree finds in-tree plugins).
set(AGARRE_BUILD_PLUGIN_DIR ${CMAKE_BINARY_DIR}/lib/agarre/plugins)
set(AGARRE_INSTALL_PLUGIN_DIR ${CMAKE_INSTALL_LIBDIR}/agarre/plugins)
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)
set(CMAKE_LIBRARY_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/lib)

find_package(Threads REQUIRED)
find_package(Boost 1.74 REQUIRED)
find_package(tinyxml2 REQUIRED)
find_package(spdlog REQUIRED)
find_package(CLI11 REQUIRED)
find_package(nlohmann_json REQUIRED)
find_package(OpenCV 4 REQUIRED COMPONENTS core)

include(AgarrePlugin)
include(AgarreAlgorithmLibrary)
include(AgarrePathDefinitions)

# The MPEG-7 silhouettes that tests, benchmarks and examples read: in the repository, so that a
# clone alone has them (data/README.md says where they come from and under which terms).
set(AGARRE_MPEG7_DIR "${PROJECT_SOURCE_DIR}/data/mpeg7-dev")

add_subdirectory(framework)
add_subdirectory(plugins)
if(AGARRE_WITH_SIM AND AGARRE_WITH_VISION)
  add_subdirectory(sim)
endif()

if(AGARRE_BUILD_TESTS)
  enable_testing()
  find_package(Catch2 2 REQUIRED)
  include(AgarreContract)
  add_subdirectory(tests)
endif()
if(AGARRE_BUILD_BENCHMARKS)
  find_package(benchmark REQUIRED)
  add_subdirectory(bench)
endif()
if(AGARRE_BUILD_FUZZERS)
  add_subdirectory(tests/fuzz)
endif()

# Last, when every target exists: each reuses one of the shared precompiled headers.
agarre_use_precompiled_headers()

install(DIRECTORY behaviors/ DESTINATION ${CMAKE_INSTALL_DATADIR}/agarre/behaviors)
install(DIRECTORY tasks/ DESTINATION ${CMAKE_INSTALL_DATADIR}/agarre/tasks)
# The images tasks/data/grasp_examples.txt lists (paths relative to it), at the same place
# relative to the installed tasks.
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS tasks/data/grasp_examples.txt)
file(STRINGS tasks/data/grasp_examples.txt agarre_example_images REGEX "^[^#].*\\.png$")
list(TRANSFORM agarre_example_images REPLACE "^\\.\\./\\.\\./" "")
install(FILES ${agarre_example_images} DESTINATION ${CMAKE_INSTALL_DATADIR}/agarre/data/mpeg7-dev)
include(AgarreInstall)

# `cmake --build <dir> --target plugin-reference` regenerates docs/plugin-reference.md.
add_custom_target(plugin-reference
  COMMAND $<TARGET_FILE:agarre> describe --markdown -o ${PROJECT_SOURCE_DIR}/docs/plugin-reference.md
  DEPENDS agarre agarre_demo agarre_core
  COMMENT "Generating docs/plugin-reference.md from the in-tree plugins")
