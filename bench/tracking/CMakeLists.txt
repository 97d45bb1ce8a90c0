# Grasp tracking (issue 5): one tracking step on a ~500-point contour with each translation
# method (moments, homography, B-spline), and the stereo translation; B-spline set-up and one
# tracker step. Results in docs/benchmarks.md (section 10), docs/tracking.md and docs/bspline.md.
add_executable(agarre_tracking_translation_bench translation_bench.cpp)
target_link_libraries(agarre_tracking_translation_bench PRIVATE
  agarre::tracking_translation agarre::tracking_bspline opencv_imgproc benchmark::benchmark)
agarre_set_warnings(agarre_tracking_translation_bench)

add_executable(agarre_tracking_bspline_bench bspline_bench.cpp)
target_link_libraries(agarre_tracking_bspline_bench PRIVATE
  agarre::tracking_bspline opencv_imgproc benchmark::benchmark)
agarre_set_warnings(agarre_tracking_bspline_bench)
