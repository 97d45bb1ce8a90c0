# libFuzzer target for the task loader (docs/fuzzing.md). Built only with
# AGARRE_BUILD_FUZZERS (the `fuzz` preset, clang); never part of the test suite.
if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  message(FATAL_ERROR "AGARRE_BUILD_FUZZERS needs clang for libFuzzer: configure with `cmake --preset fuzz`")
endif()

set(agarre_fuzz_sanitizers -fsanitize=address,undefined -fno-sanitize-recover=undefined -fno-omit-frame-pointer)

# The framework is what is fuzzed: it gets coverage instrumentation and the sanitizers. The
# link option is PUBLIC so that every executable using it (the CLI too) has the runtimes.
target_compile_options(agarre_framework PRIVATE -fsanitize=fuzzer-no-link ${agarre_fuzz_sanitizers})
target_link_options(agarre_framework PUBLIC -fsanitize=address,undefined)

add_executable(agarre_task_loader_fuzz task_loader_fuzz.cpp)
target_compile_options(agarre_task_loader_fuzz PRIVATE -fsanitize=fuzzer ${agarre_fuzz_sanitizers})
target_link_options(agarre_task_loader_fuzz PRIVATE -fsanitize=fuzzer,address,undefined)
target_link_libraries(agarre_task_loader_fuzz PRIVATE agarre::framework)
# The build's plugin folder and the XML corpus (absolute paths): only on the file that uses them
# (cmake/AgarrePathDefinitions.cmake).
agarre_path_definitions(agarre_task_loader_fuzz SOURCES task_loader_fuzz.cpp DEFINITIONS
  AGARRE_FUZZ_PLUGIN_DIR="${AGARRE_BUILD_PLUGIN_DIR}"
  AGARRE_FUZZ_TASK_DIR="${PROJECT_SOURCE_DIR}/tests/xml/cases")
agarre_set_warnings(agarre_task_loader_fuzz)
add_dependencies(agarre_task_loader_fuzz agarre_demo agarre_core)

# The other formats agarre reads (issue 17): each target instruments the library it fuzzes.
function(agarre_add_format_fuzzer NAME SOURCE)
  cmake_parse_arguments(ARG "" "" "LIBRARIES;INSTRUMENT" ${ARGN})
  foreach(lib ${ARG_INSTRUMENT})
    if(NOT TARGET ${lib})
      message(STATUS "fuzz target ${NAME} left out: ${lib} is not built")
      return()
    endif()
    get_target_property(real ${lib} ALIASED_TARGET)
    if(NOT real)
      set(real ${lib})
    endif()
    target_compile_options(${real} PRIVATE -fsanitize=fuzzer-no-link ${agarre_fuzz_sanitizers})
    target_link_options(${real} INTERFACE -fsanitize=address,undefined)
  endforeach()
  add_executable(${NAME} ${SOURCE})
  target_compile_options(${NAME} PRIVATE -fsanitize=fuzzer ${agarre_fuzz_sanitizers})
  target_link_options(${NAME} PRIVATE -fsanitize=fuzzer,address,undefined)
  target_link_libraries(${NAME} PRIVATE ${ARG_LIBRARIES} ${ARG_INSTRUMENT})
  target_include_directories(${NAME} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  agarre_set_warnings(${NAME})
endfunction()

agarre_add_format_fuzzer(agarre_image_file_fuzz image_file_fuzz.cpp INSTRUMENT agarre::vision_image_file LIBRARIES opencv_imgcodecs)
agarre_add_format_fuzzer(agarre_recording_fuzz recording_fuzz.cpp INSTRUMENT agarre::framework)
agarre_add_format_fuzzer(agarre_control_line_fuzz control_line_fuzz.cpp INSTRUMENT agarre::framework)
if(TARGET agarre_control_line_fuzz)
  agarre_path_definitions(agarre_control_line_fuzz SOURCES control_line_fuzz.cpp DEFINITIONS AGARRE_FUZZ_PLUGIN_DIR="${AGARRE_BUILD_PLUGIN_DIR}")
  add_dependencies(agarre_control_line_fuzz agarre_demo)
endif()
agarre_add_format_fuzzer(agarre_scene_fuzz scene_fuzz.cpp INSTRUMENT agarre::sim_scene)
if(TARGET agarre_scene_fuzz)
  agarre_path_definitions(agarre_scene_fuzz SOURCES scene_fuzz.cpp DEFINITIONS AGARRE_FUZZ_SCENE_DIR="${PROJECT_SOURCE_DIR}/sim/scenes")
endif()
agarre_add_format_fuzzer(agarre_calibration_fuzz calibration_fuzz.cpp INSTRUMENT agarre::vision_camera)
agarre_add_format_fuzzer(agarre_object_file_fuzz object_file_fuzz.cpp INSTRUMENT agarre::sim_geometry)
agarre_add_format_fuzzer(agarre_landmark_fuzz landmark_fuzz.cpp INSTRUMENT agarre::control_target)
