# The grasp campaign (issue 8): agarre-campaign runs many grasp missions as child processes of
# `agarre run` and summarizes them. The pure parts (mission lists, shards, scene files, reports,
# intervals, summaries) are a library tested in tests/campaign.
agarre_add_algorithm_library(agarre_campaign_core ALIAS campaign_core
  SOURCES
  src/plan.cpp
  src/scene_writer.cpp
  src/results.cpp
  src/runner.cpp
  src/mission_record.cpp
  PUBLIC nlohmann_json::nlohmann_json
  PRIVATE agarre::text)

# The campaign's figure, on the mission report's charts (OpenCV).
find_package(OpenCV 4 REQUIRED COMPONENTS core imgcodecs)
agarre_add_algorithm_library(agarre_campaign_figure ALIAS campaign_figure
  SOURCES src/campaign_figure.cpp
  PUBLIC agarre::campaign_core agarre::mission_report opencv_core)

# Any folder of silhouette images as object files (--silhouettes), checked by the simulation's loader.
agarre_add_algorithm_library(agarre_campaign_objects ALIAS campaign_objects
  SOURCES src/silhouette_objects.cpp
  PUBLIC agarre::sim_geometry
  PRIVATE agarre::campaign_core agarre::text)

add_executable(agarre-campaign main.cpp)
target_link_libraries(agarre-campaign PRIVATE agarre::campaign_core agarre::campaign_figure agarre::campaign_objects agarre::text
  opencv_imgcodecs CLI11::CLI11)
agarre_set_warnings(agarre-campaign)
