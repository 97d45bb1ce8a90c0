# Unit tests of the stereo head and calibration model (plugins/vision/camera). Catch2's shared
# main (agarre_catch_main), not the framework: the library has no framework dependency and
# neither have its tests.
add_executable(agarre_vision_camera_tests
  rigid_transform_test.cpp
  intrinsics_test.cpp
  stereo_head_test.cpp
  projection_reconstruction_test.cpp
  camera_configuration_test.cpp
  calibration_io_opencv_test.cpp
  calibration_io_ros_test.cpp
  calibration_io_xml_test.cpp
  corrupted_files_test.cpp
  test_files.cpp
)
target_link_libraries(agarre_vision_camera_tests PRIVATE agarre_catch_main agarre::vision_camera Catch2::Catch2)
# The sample files, the simulated head's calibration and a scratch folder in the build tree
# (absolute paths): only on test_files.cpp, which the tests ask for them (test_files.hpp;
# cmake/AgarrePathDefinitions.cmake).
agarre_path_definitions(agarre_vision_camera_tests SOURCES test_files.cpp DEFINITIONS
  VISION_CAMERA_TEST_DATA_DIR="${CMAKE_CURRENT_SOURCE_DIR}/data"
  VISION_CAMERA_SIM_CALIBRATION="${CMAKE_CURRENT_SOURCE_DIR}/../../plugins/vision/camera/data/sim_stereo_head.xml"
  VISION_CAMERA_SCRATCH_DIR="${CMAKE_CURRENT_BINARY_DIR}/scratch")
agarre_set_warnings(agarre_vision_camera_tests)
catch_discover_tests(agarre_vision_camera_tests TEST_PREFIX "vision camera: ")
