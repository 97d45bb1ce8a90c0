# Unit tests of the B-spline library (thesis §4.4, §5.3.1): fits to contours of reference
# splines and of MPEG-7 silhouettes, RRP round trips, and the tracker on synthetic sequences.
find_package(OpenCV 4 REQUIRED COMPONENTS core imgproc imgcodecs)

add_executable(agarre_tracking_bspline_tests
  main.cpp
  shapes.cpp
  bspline_test.cpp
  characteristic_points_test.cpp
  setup_test.cpp
  rrp_test.cpp
  similarity_test.cpp
  tracker_test.cpp
)
target_link_libraries(agarre_tracking_bspline_tests PRIVATE
  agarre::tracking_bspline opencv_imgcodecs opencv_imgproc Catch2::Catch2)
target_compile_definitions(agarre_tracking_bspline_tests PRIVATE AGARRE_MPEG7_DIR="${AGARRE_MPEG7_DIR}"
  AGARRE_TRACKING_TEST_DATA="${CMAKE_CURRENT_SOURCE_DIR}/data")
agarre_set_warnings(agarre_tracking_bspline_tests)
catch_discover_tests(agarre_tracking_bspline_tests TEST_PREFIX "tracking bspline: ")
