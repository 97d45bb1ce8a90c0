# Test suite (Catch2 2.x). Each folder owns its CMakeLists; all tests register with CTest.
include(Catch)

# Catch2's main, compiled once for every test executable (each links it).
add_library(agarre_catch_main STATIC support/catch_main.cpp)
target_link_libraries(agarre_catch_main PUBLIC Catch2::Catch2)
agarre_set_warnings(agarre_catch_main)

# Shared test support: helpers to load tasks against the in-tree plugins.
add_library(agarre_test_support STATIC support/test_support.cpp)
target_include_directories(agarre_test_support PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/support)
target_link_libraries(agarre_test_support PUBLIC agarre_catch_main agarre::framework Catch2::Catch2)
# The build's plugin folder, the source tree root and the tests' binary folder: absolute paths,
# given to test_support.cpp alone; tests ask it for them (plugin_dir(), source_dir(),
# test_binary_dir() in test_support.hpp), so that no test source carries a path in its
# definitions (cmake/AgarrePathDefinitions.cmake).
agarre_path_definitions(agarre_test_support SOURCES support/test_support.cpp DEFINITIONS
  AGARRE_TEST_PLUGIN_DIR="${AGARRE_BUILD_PLUGIN_DIR}"
  AGARRE_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  AGARRE_TEST_BINARY_DIR="${CMAKE_CURRENT_BINARY_DIR}")
agarre_set_warnings(agarre_test_support)
if(AGARRE_WITH_VISION)
  # The vision plugins load OpenCV's video I/O, whose back-ends (FFmpeg, GStreamer) allocate
  # once when loaded and are unloaded with the last plugin at exit; LeakSanitizer then reports
  # that memory as leaked from an unknown module. Test executables keep videoio loaded.
  find_package(OpenCV 4 REQUIRED COMPONENTS videoio)
  target_link_libraries(agarre_test_support PUBLIC opencv_videoio)
  target_compile_definitions(agarre_test_support PRIVATE AGARRE_TEST_KEEP_VIDEOIO)
endif()

# Tests that render with Mesa (llvmpipe through EGL or OSMesa): in sanitizer builds Mesa leaves
# allocations at exit inside driver modules it has already unloaded, which LeakSanitizer reports
# as "<unknown module>" and no suppression can name. Those tests run with leak detection off
# (AddressSanitizer and UBSan stay on); every other test keeps it.
if(CMAKE_CXX_FLAGS MATCHES "sanitize=address")
  set(AGARRE_GL_TEST_PROPERTIES ENVIRONMENT "ASAN_OPTIONS=detect_leaks=0:abort_on_error=1")
else()
  set(AGARRE_GL_TEST_PROPERTIES "")
endif()

# Every test folder with a CMakeLists.txt (unit, xml, fixtures, contract, alloc, vision_*, ...).
file(GLOB test_dirs LIST_DIRECTORIES true RELATIVE ${CMAKE_CURRENT_SOURCE_DIR} ${CMAKE_CURRENT_SOURCE_DIR}/*)
list(SORT test_dirs)
foreach(dir ${test_dirs})
  if(dir MATCHES "^vision_" AND NOT AGARRE_WITH_VISION)
    continue()
  endif()
  if(dir MATCHES "^grasp_" AND NOT (AGARRE_WITH_GRASP AND AGARRE_WITH_VISION))
    continue()
  endif()
  if(dir MATCHES "^tracking_" AND NOT (AGARRE_WITH_TRACKING AND AGARRE_WITH_GRASP AND AGARRE_WITH_VISION))
    continue()
  endif()
  if(dir MATCHES "^control_" AND NOT (AGARRE_WITH_CONTROL AND AGARRE_WITH_VISION))
    continue()
  endif()
  if(dir MATCHES "^sim_" AND NOT (AGARRE_WITH_SIM AND AGARRE_WITH_VISION AND TARGET agarre::control_calibration))
    continue()
  endif()
  # tests/sim_<part> needs sim/<part>; the integration tests (sim_world, ...) need every part.
  if(dir MATCHES "^sim_(.*)$")
    set(sim_part ${CMAKE_MATCH_1})
    if(sim_part IN_LIST AGARRE_SIM_ALL_PARTS AND NOT sim_part IN_LIST AGARRE_SIM_PARTS)
      continue()
    endif()
    if(NOT sim_part IN_LIST AGARRE_SIM_ALL_PARTS AND NOT "components" IN_LIST AGARRE_SIM_PARTS)
      continue()
    endif()
  endif()
  if(NOT dir STREQUAL "fuzz" AND EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${dir}/CMakeLists.txt)
    add_subdirectory(${dir})
  endif()
endforeach()
