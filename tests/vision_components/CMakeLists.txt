# Tests of the vision plugin's components, run as tasks through the real loader and executor:
# sensors, perception filters, the active-sensing loop, viewers, and their bad input.
file(GLOB vision_component_tests CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_test.cpp ${CMAKE_CURRENT_SOURCE_DIR}/*_fixture.cpp)
add_executable(agarre_vision_component_tests ${vision_component_tests})
target_link_libraries(agarre_vision_component_tests PRIVATE
  agarre_test_support agarre::vision_ports agarre::vision_perception agarre::vision_camera agarre::vision_drawing
  opencv_imgcodecs opencv_videoio spdlog::spdlog)
# The MPEG-7 silhouettes (AGARRE_MPEG7_DIR, an absolute path): only on the file that reads them
# (cmake/AgarrePathDefinitions.cmake).
agarre_path_definitions(agarre_vision_component_tests SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/synthetic_stereo_test.cpp
  DEFINITIONS AGARRE_MPEG7_DIR="${AGARRE_MPEG7_DIR}")
agarre_set_warnings(agarre_vision_component_tests)
add_dependencies(agarre_vision_component_tests agarre agarre_vision agarre_core agarre_demo)
catch_discover_tests(agarre_vision_component_tests TEST_PREFIX "vision components: ")
