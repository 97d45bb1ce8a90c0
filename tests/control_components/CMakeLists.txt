# Tests of the control plugin's components, run as tasks through the real loader and executor:
# the target generator against the library on synthetic stereo grasps (the rule of §6.4, the
# feasibility, refused parameters), the visual servo against the control law (signals once per
# episode, refused parameters), a closed loop through both components on a kinematic plant, the
# control.Target encoding, and the agarre-landmark command on rendered template images.
# Built with the control plugin (which needs the grasp package); ViSP is not needed.
if(NOT TARGET agarre_control OR NOT TARGET agarre-landmark)
  message(STATUS "The control plugin is not built: its component tests are not built")
  return()
endif()
find_package(OpenCV 4 REQUIRED COMPONENTS core imgproc imgcodecs)
add_executable(agarre_control_component_tests
  control_fixture.cpp
  port_type_test.cpp
  target_generator_test.cpp
  visual_servo_test.cpp
  closed_loop_test.cpp
  landmark_tool_test.cpp
  # The hand-computed scene of the target library's tests (landmark, planar object, views).
  ${PROJECT_SOURCE_DIR}/tests/control_target/target_scene.cpp)
target_include_directories(agarre_control_component_tests PRIVATE ${PROJECT_SOURCE_DIR}/tests/control_target)
target_link_libraries(agarre_control_component_tests PRIVATE
  agarre_test_support agarre_control_test_support agarre::control_ports agarre::control_target agarre::control_servo
  agarre::grasp_ports agarre::vision_ports agarre::vision_camera opencv_imgproc opencv_imgcodecs)
# The agarre-landmark command of this build, the simulated head's landmark file and its
# calibration file (absolute paths): each only on the files that use it
# (cmake/AgarrePathDefinitions.cmake).
agarre_path_definitions(agarre_control_component_tests SOURCES landmark_tool_test.cpp
  DEFINITIONS AGARRE_LANDMARK_TOOL="$<TARGET_FILE:agarre-landmark>")
agarre_path_definitions(agarre_control_component_tests SOURCES target_generator_test.cpp
  DEFINITIONS AGARRE_SIM_LANDMARK="${AGARRE_SIM_LANDMARK}")
agarre_path_definitions(agarre_control_component_tests
  SOURCES landmark_tool_test.cpp target_generator_test.cpp visual_servo_test.cpp
  DEFINITIONS AGARRE_SIM_STEREO_HEAD_CALIBRATION="${AGARRE_SIM_STEREO_HEAD_CALIBRATION}")
agarre_set_warnings(agarre_control_component_tests)
add_dependencies(agarre_control_component_tests agarre agarre_control agarre-landmark)
catch_discover_tests(agarre_control_component_tests TEST_PREFIX "control components: ")
