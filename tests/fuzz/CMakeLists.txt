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
