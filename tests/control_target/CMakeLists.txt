# Tests of the target generator library (plugins/control/target, thesis §6.4): the landmark
# segment, its file and the off-line procedure on rendered template images, the target grasp
# and bounding-box models on hand-computed cases, the feasibility tests and the generator's rule.
find_package(OpenCV 4 REQUIRED COMPONENTS core imgproc)
add_executable(agarre_control_target_tests
  main.cpp
  target_scene.cpp
  landmark_test.cpp
  landmark_file_test.cpp
  landmark_procedure_test.cpp
  target_models_test.cpp
  target_generator_test.cpp
)
target_link_libraries(agarre_control_target_tests PRIVATE
  agarre::control_target agarre_control_test_support opencv_imgproc Catch2::Catch2)
target_compile_definitions(agarre_control_target_tests PRIVATE
  CONTROL_TARGET_SCRATCH_DIR="${CMAKE_CURRENT_BINARY_DIR}/scratch")
agarre_set_warnings(agarre_control_target_tests)
catch_discover_tests(agarre_control_target_tests TEST_PREFIX "control target: ")
