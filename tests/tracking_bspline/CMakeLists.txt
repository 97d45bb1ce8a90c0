# Unit tests of the B-spline library (thesis §4.4, §5.3.1): fits to contours of reference
# splines and of MPEG-7 silhouettes, RRP round trips, and the tracker on synthetic sequences.
find_package(OpenCV 4 REQUIRED COMPONENTS core imgproc imgcodecs)

add_executable(agarre_tracking_bspline_tests
  shapes.cpp
  bspline_test.cpp
  characteristic_points_test.cpp
  setup_test.cpp
  rrp_test.cpp
  polyline_index_test.cpp
  similarity_test.cpp
  tracker_test.cpp
  caches_test.cpp
)
target_link_libraries(agarre_tracking_bspline_tests PRIVATE agarre_catch_main
  agarre::tracking_bspline opencv_imgcodecs opencv_imgproc Catch2::Catch2)
# The MPEG-7 silhouettes (AGARRE_MPEG7_DIR) and this folder's data/ (absolute paths): only on
# the file that reads each (cmake/AgarrePathDefinitions.cmake).
agarre_path_definitions(agarre_tracking_bspline_tests SOURCES shapes.cpp
  DEFINITIONS AGARRE_MPEG7_DIR="${AGARRE_MPEG7_DIR}")
agarre_path_definitions(agarre_tracking_bspline_tests SOURCES setup_test.cpp
  DEFINITIONS AGARRE_TRACKING_TEST_DATA="${CMAKE_CURRENT_SOURCE_DIR}/data")
agarre_set_warnings(agarre_tracking_bspline_tests)
catch_discover_tests(agarre_tracking_bspline_tests TEST_PREFIX "tracking bspline: ")
