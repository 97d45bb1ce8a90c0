# Unit tests of the grasp-search library (thesis §5.1, §5.2) on analytic shapes drawn into
# binary images, and against the brute-force reference on the MPEG-7 silhouettes.
find_package(OpenCV 4 REQUIRED COMPONENTS core imgproc imgcodecs)

add_executable(agarre_grasp_search_tests
  shapes.cpp
  curvature_test.cpp
  regions_test.cpp
  evaluation_test.cpp
  search_test.cpp
  facing_point_test.cpp
  finger_pads_test.cpp
  description_test.cpp
  degenerate_test.cpp
  brute_force_test.cpp
  pairs_test.cpp
  learned_quality_test.cpp
)
target_link_libraries(agarre_grasp_search_tests PRIVATE agarre_catch_main
  agarre::grasp_search opencv_imgcodecs opencv_imgproc Catch2::Catch2)
# The MPEG-7 silhouettes (AGARRE_MPEG7_DIR, an absolute path): only on the file that reads them
# (cmake/AgarrePathDefinitions.cmake).
agarre_path_definitions(agarre_grasp_search_tests SOURCES brute_force_test.cpp pairs_test.cpp finger_pads_test.cpp
  DEFINITIONS AGARRE_MPEG7_DIR="${AGARRE_MPEG7_DIR}")
agarre_set_warnings(agarre_grasp_search_tests)
catch_discover_tests(agarre_grasp_search_tests TEST_PREFIX "grasp search: ")
