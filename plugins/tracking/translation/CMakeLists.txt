# Grasp translation between object descriptions (thesis §5.3.2 second-order moments, §5.3.3
# homography), the grasp search and tracking filter (§5.4, algorithm 5.2) with optional smoothing
# and prediction of the grasp points, and the external (stereo) translation. Framework-free.
find_package(OpenCV 4 REQUIRED COMPONENTS core imgproc calib3d)
agarre_add_algorithm_library(agarre_tracking_translation ALIAS tracking_translation
  SOURCES
  src/contour_snapping.cpp
  src/moments_translator.cpp
  src/curvature_matching.cpp
  src/homography_translator.cpp
  src/point_filter.cpp
  src/grasp_tracker.cpp
  src/stereo_translation.cpp
  src/disparity_transfer.cpp
  src/circular_grasp.cpp
  PUBLIC agarre::grasp_search agarre::vision_camera opencv_core
  PRIVATE opencv_calib3d)

