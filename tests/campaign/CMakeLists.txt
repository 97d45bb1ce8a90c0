# Tests of the grasp campaign's pure parts (bench/campaign: mission lists, shards, scene files,
# reports, Wilson intervals, summaries) and of the baseline grasps (plugins/mission/baselines).
# tests/ is configured before bench/: the campaign's folder is added from here when tests are
# built (bench/CMakeLists.txt then skips it).
if(TARGET agarre_mission AND TARGET agarre::sim_world AND NOT TARGET agarre::campaign_core)
  add_subdirectory(${PROJECT_SOURCE_DIR}/bench/campaign ${PROJECT_BINARY_DIR}/bench/campaign)
endif()
if(TARGET agarre::campaign_core AND TARGET agarre::grasp_baselines)
  add_executable(agarre_campaign_tests plan_test.cpp results_test.cpp runner_test.cpp baseline_grasps_test.cpp
                                       figure_test.cpp mission_record_test.cpp silhouette_objects_test.cpp)
  target_link_libraries(agarre_campaign_tests PRIVATE agarre_catch_main agarre::campaign_core agarre::campaign_figure agarre::campaign_objects agarre::grasp_baselines
                                                      opencv_imgcodecs opencv_imgproc
                                                      Catch2::Catch2)
  agarre_set_warnings(agarre_campaign_tests)
  catch_discover_tests(agarre_campaign_tests TEST_PREFIX "campaign: ")
endif()
