# The report of a mission run (issue 8, "what a run leaves"): readers of the CSV series and the
# JSON run report, OpenCV line charts, the mission's figures (thesis figures 6.9, 6.10), the HTML
# page (library agarre_mission_report), and the command agarre-mission-report that `agarre report
# DIR` runs. No framework dependency.
find_package(OpenCV 4 REQUIRED COMPONENTS core imgproc imgcodecs videoio)
agarre_add_algorithm_library(agarre_mission_report ALIAS mission_report
  SOURCES src/series_table.cpp src/run_report.cpp src/plot.cpp src/mission_figures.cpp src/report_page.cpp src/report_writer.cpp
  PUBLIC opencv_core
  PRIVATE agarre::text opencv_imgproc opencv_imgcodecs opencv_videoio nlohmann_json::nlohmann_json)

add_executable(agarre-mission-report tool/agarre_mission_report.cpp)
target_link_libraries(agarre-mission-report PRIVATE agarre::mission_report CLI11::CLI11)
# Named agarre-report, so that `agarre report DIR` finds it (framework/cli/external_commands.hpp).
set_target_properties(agarre-mission-report PROPERTIES OUTPUT_NAME agarre-report)
agarre_set_warnings(agarre-mission-report)
install(TARGETS agarre-mission-report RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
