# The approach's closed loop per stereo frame over a folder of silhouettes (issue 24): perception
# of both images, grasp search and B-spline tracking, stereo translation, target generator and
# control law, timed per stage. Results and the command in docs/benchmarks.md.
add_executable(agarre-bench-stereo-loop stereo_loop_main.cpp stereo_loop.cpp)
target_link_libraries(agarre-bench-stereo-loop PRIVATE
  agarre::tracking_translation agarre::tracking_bspline agarre::control_target agarre::control_servo
  agarre::vision_synthetic agarre::vision_perception agarre::vision_camera CLI11::CLI11)
agarre_set_warnings(agarre-bench-stereo-loop)
