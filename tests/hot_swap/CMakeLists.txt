# Hot swap (issue 9, docs/hot-swap.md): swaps, parameter sets, library reloads and task-file
# changes applied between cycles of a running task; the watch of rebuilt libraries and changed
# task files; the control channel and `agarre ctl` end to end; 1000 reloads without growth.
#
# The swap fixture: one source built as five variants, each into a folder of its own under the
# build tree (never on the default plugin search path), all named swap_fixture.so so that a
# test can put one over another, as a rebuild does. See swap_fixture.cpp.
set(AGARRE_SWAP_FIXTURE_DIR ${CMAKE_CURRENT_BINARY_DIR}/swap_fixture)
set(swap_fixture_targets)
foreach(variant 1 2 3 4 5)
  # Variant 4 is a rebuild with an undefined symbol (its load must fail, the old one stay).
  set(allow_undefined)
  if(variant EQUAL 4)
    set(allow_undefined ALLOW_UNDEFINED)
  endif()
  agarre_add_plugin(swap_fixture_v${variant} NO_INSTALL ${allow_undefined} SOURCES swap_fixture.cpp
    OUTPUT_DIRECTORY ${AGARRE_SWAP_FIXTURE_DIR}/v${variant})
  set_target_properties(swap_fixture_v${variant} PROPERTIES OUTPUT_NAME swap_fixture)
  target_compile_definitions(swap_fixture_v${variant} PRIVATE SWAP_FIXTURE_VARIANT=${variant})
  list(APPEND swap_fixture_targets swap_fixture_v${variant})
endforeach()

add_executable(agarre_hot_swap_tests
  hot_swap_support.cpp
  swap_test.cpp
  reload_test.cpp
  task_file_test.cpp
  control_test.cpp
  control_peer_test.cpp)
target_link_libraries(agarre_hot_swap_tests PRIVATE agarre_test_support spdlog::spdlog nlohmann_json::nlohmann_json)
# The swap fixture's folder and the agarre command of this build (absolute paths): only on the
# files that use them (cmake/AgarrePathDefinitions.cmake).
agarre_path_definitions(agarre_hot_swap_tests SOURCES hot_swap_support.cpp
  DEFINITIONS AGARRE_SWAP_FIXTURE_DIR="${AGARRE_SWAP_FIXTURE_DIR}")
agarre_path_definitions(agarre_hot_swap_tests SOURCES control_test.cpp DEFINITIONS AGARRE_CLI="$<TARGET_FILE:agarre>")
agarre_set_warnings(agarre_hot_swap_tests)
add_dependencies(agarre_hot_swap_tests agarre agarre_demo ${swap_fixture_targets})
catch_discover_tests(agarre_hot_swap_tests TEST_PREFIX "hot swap: ")

# The grasp-tracking swap: the translation of a running grasp tracker changed mid-sequence.
if(AGARRE_WITH_TRACKING AND TARGET agarre_tracking)
  add_executable(agarre_hot_swap_tracking_tests hot_swap_support.cpp grasp_tracking_swap_test.cpp)
  target_link_libraries(agarre_hot_swap_tracking_tests PRIVATE agarre_test_support)
  # hot_swap_support.cpp already has it (source-file properties are the directory's): a no-op
  # that keeps this target's needs written down.
  agarre_path_definitions(agarre_hot_swap_tracking_tests SOURCES hot_swap_support.cpp
    DEFINITIONS AGARRE_SWAP_FIXTURE_DIR="${AGARRE_SWAP_FIXTURE_DIR}")
  agarre_set_warnings(agarre_hot_swap_tracking_tests)
  add_dependencies(agarre_hot_swap_tracking_tests agarre_vision agarre_grasp agarre_tracking)
  catch_discover_tests(agarre_hot_swap_tracking_tests TEST_PREFIX "hot swap: ")
endif()
