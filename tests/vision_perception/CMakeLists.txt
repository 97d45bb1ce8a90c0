# Unit tests of the primary-perception library (thesis §4.2, §4.5) on synthetic images with
# ground truth and on the MPEG-7 silhouettes.
find_package(OpenCV 4 REQUIRED COMPONENTS core imgproc imgcodecs)

add_executable(agarre_vision_perception_tests
  ground_truth.cpp
  binarization_test.cpp
  histogram_analysis_test.cpp
  contour_test.cpp
  extraction_test.cpp
  moments_test.cpp
  selection_test.cpp
  bad_input_test.cpp
  mpeg7_test.cpp
)
target_link_libraries(agarre_vision_perception_tests PRIVATE agarre_catch_main
  agarre::vision_perception opencv_imgcodecs Catch2::Catch2)
# The MPEG-7 silhouettes (AGARRE_MPEG7_DIR, an absolute path): only on the file that reads them
# (cmake/AgarrePathDefinitions.cmake).
agarre_path_definitions(agarre_vision_perception_tests SOURCES mpeg7_test.cpp
  DEFINITIONS AGARRE_MPEG7_DIR="${AGARRE_MPEG7_DIR}")
agarre_set_warnings(agarre_vision_perception_tests)
catch_discover_tests(agarre_vision_perception_tests TEST_PREFIX "vision perception: ")
