# Tests of the report of a mission run (plugins/mission/report, issue 8 "what a run leaves"):
# the CSV and JSON readers on good and bad files, the figures from a small synthetic series, the
# HTML page and the command's exit codes; `agarre run --out` with a tiny task. Fast (no
# simulation); the whole mission is tests/mission.
if(NOT TARGET agarre_mission_report)
  return()
endif()
find_package(OpenCV 4 REQUIRED COMPONENTS core imgcodecs videoio)
add_executable(agarre_mission_report_tests readers_test.cpp figures_test.cpp page_test.cpp out_option_test.cpp synthetic_run.cpp)
target_link_libraries(agarre_mission_report_tests PRIVATE agarre_test_support agarre::mission_report opencv_imgcodecs opencv_videoio
                      nlohmann_json::nlohmann_json Catch2::Catch2)
# The report command and the agarre command of this build (absolute paths): each only on the
# file that runs it (cmake/AgarrePathDefinitions.cmake).
agarre_path_definitions(agarre_mission_report_tests SOURCES page_test.cpp
  DEFINITIONS AGARRE_MISSION_REPORT_TOOL="$<TARGET_FILE:agarre-mission-report>")
agarre_path_definitions(agarre_mission_report_tests SOURCES out_option_test.cpp
  DEFINITIONS AGARRE_CLI_PATH="$<TARGET_FILE:agarre>")
add_dependencies(agarre_mission_report_tests agarre-mission-report agarre agarre_demo)
agarre_set_warnings(agarre_mission_report_tests)
catch_discover_tests(agarre_mission_report_tests TEST_PREFIX "mission report: ")
