# Synthetic stereo views (thesis §4.1, eqs. 4.14-4.15): the exact images of a planar object lying
# parallel to the image planes, for examples, tests and benchmarks before the simulator exists.
# A plain library: no framework dependency.
agarre_add_algorithm_library(agarre_vision_synthetic ALIAS vision_synthetic
  SOURCES
  src/silhouette.cpp
  src/planar_view.cpp
  src/simulated_stereo_head.cpp
  PUBLIC agarre::vision_camera opencv_core
  PRIVATE agarre::vision_image_file opencv_imgproc opencv_imgcodecs)
