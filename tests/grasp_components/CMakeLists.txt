# Tests of the grasp plugin's components, run as tasks through the real loader and executor:
# the grasp search filter against the library, its absent and failed cases and its signal, the
# port types' encodings, the grasp viewer, and the offline task on still images.
file(GLOB grasp_component_tests CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_test.cpp ${CMAKE_CURRENT_SOURCE_DIR}/*_fixture.cpp)
add_executable(agarre_grasp_component_tests ${grasp_component_tests})
target_link_libraries(agarre_grasp_component_tests PRIVATE
  agarre_test_support agarre::grasp_ports agarre::grasp_search agarre::grasp_drawing
  agarre::vision_ports agarre::vision_perception opencv_imgcodecs opencv_imgproc)
agarre_set_warnings(agarre_grasp_component_tests)
add_dependencies(agarre_grasp_component_tests agarre agarre_vision agarre_grasp)
catch_discover_tests(agarre_grasp_component_tests TEST_PREFIX "grasp components: ")
