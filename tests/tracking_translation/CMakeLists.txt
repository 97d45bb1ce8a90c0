# Tests of the grasp translation and tracking library (thesis §5.3, §5.4, issue 5; the B-spline
# translation of the B-spline library beside the others): shapes moved
# by known similarities and homographies, stereo pairs from the calibration model, algorithm 5.2
# branch by branch, and the smoothing and prediction filters on a noisy sequence.
find_package(OpenCV 4 REQUIRED COMPONENTS core imgproc imgcodecs calib3d)

add_executable(agarre_tracking_translation_tests
  scenes.cpp
  translation_test.cpp
  stereo_test.cpp
  tracker_test.cpp
  filter_test.cpp
)
target_link_libraries(agarre_tracking_translation_tests PRIVATE agarre_catch_main
  agarre::tracking_translation agarre::tracking_bspline agarre::vision_synthetic opencv_imgcodecs opencv_imgproc Catch2::Catch2)
# The MPEG-7 silhouettes (AGARRE_MPEG7_DIR, an absolute path): only on the files that read them
# (cmake/AgarrePathDefinitions.cmake).
agarre_path_definitions(agarre_tracking_translation_tests SOURCES scenes.cpp translation_test.cpp
  DEFINITIONS AGARRE_MPEG7_DIR="${AGARRE_MPEG7_DIR}")
agarre_set_warnings(agarre_tracking_translation_tests)
catch_discover_tests(agarre_tracking_translation_tests TEST_PREFIX "tracking translation: ")
