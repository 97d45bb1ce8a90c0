# The grasp viewer's drawing (thesis figures 5.7 and 5.10): grasp regions along the contours,
# candidate grasps as double arrows, the selected grasp highlighted with its evaluation, and a
# legend. Plain C++ on OpenCV, no framework dependency.
agarre_add_algorithm_library(agarre_grasp_drawing ALIAS grasp_drawing
  SOURCES src/grasp_drawing.cpp
  PUBLIC agarre::grasp_search opencv_core opencv_imgproc)
