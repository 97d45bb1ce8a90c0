# Tests of the target generator library (plugins/control/target, thesis §6.4): the landmark
# segment, its file and the off-line procedure on rendered template images, the target grasp
# and bounding-box models on hand-computed cases, the feasibility tests and the generator's rule.
find_package(OpenCV 4 REQUIRED COMPONENTS core imgproc)
add_executable(agarre_control_target_tests
  target_scene.cpp
  landmark_test.cpp
  landmark_file_test.cpp
  landmark_procedure_test.cpp
  target_models_test.cpp
  target_generator_test.cpp
)
target_link_libraries(agarre_control_target_tests PRIVATE agarre_catch_main
  agarre::control_target agarre_control_test_support opencv_imgproc Catch2::Catch2)
# A scratch folder in the build tree (an absolute path): only on the file that writes there
# (cmake/AgarrePathDefinitions.cmake).
agarre_path_definitions(agarre_control_target_tests SOURCES landmark_file_test.cpp
  DEFINITIONS CONTROL_TARGET_SCRATCH_DIR="${CMAKE_CURRENT_BINARY_DIR}/scratch")
agarre_set_warnings(agarre_control_target_tests)
catch_discover_tests(agarre_control_target_tests TEST_PREFIX "control target: ")
