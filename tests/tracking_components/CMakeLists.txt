# Tests of the tracking plugin's components, run as tasks through the real loader and executor:
# the grasp tracking filter (algorithm 5.2) on a plate moved by known similarities, the stereo
# translation against the ground-truth disparity, the B-spline tracker on grey images, refused
# parameters, and the example task end to end.
file(GLOB tracking_component_tests CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_test.cpp ${CMAKE_CURRENT_SOURCE_DIR}/*_fixture.cpp)
add_executable(agarre_tracking_component_tests ${tracking_component_tests})
target_link_libraries(agarre_tracking_component_tests PRIVATE
  agarre_test_support agarre::grasp_ports agarre::grasp_search agarre::vision_ports agarre::vision_perception
  agarre::vision_camera agarre::vision_synthetic opencv_imgproc opencv_videoio)
agarre_set_warnings(agarre_tracking_component_tests)
add_dependencies(agarre_tracking_component_tests agarre agarre_vision agarre_grasp agarre_tracking)
catch_discover_tests(agarre_tracking_component_tests TEST_PREFIX "tracking components: ")
