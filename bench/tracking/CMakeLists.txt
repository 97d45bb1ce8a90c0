# Grasp tracking (issue 5): one tracking step on a ~500-point contour with each translation
# method, and the stereo translation; results in docs/tracking.md.
find_package(benchmark REQUIRED)
add_executable(agarre_tracking_translation_bench translation_bench.cpp)
target_link_libraries(agarre_tracking_translation_bench PRIVATE
  agarre::tracking_translation opencv_imgproc benchmark::benchmark)
agarre_set_warnings(agarre_tracking_translation_bench)

# B-spline set-up and one tracker step on a ~500-point contour (thesis §4.4, §5.3.1); results
# in docs/bspline.md. plugins/tracking/bspline/CMakeLists.txt builds it when this folder is not
# included.
if(EXISTS ${PROJECT_SOURCE_DIR}/plugins/tracking/bspline/CMakeLists.txt)
  add_executable(agarre_tracking_bspline_bench bspline_bench.cpp)
  target_link_libraries(agarre_tracking_bspline_bench PRIVATE
    agarre::tracking_bspline opencv_imgproc benchmark::benchmark)
  agarre_set_warnings(agarre_tracking_bspline_bench)
endif()
