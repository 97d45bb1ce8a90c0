# Grasp search and evaluation on object contours, and the generic grasp description
# (thesis §5.1, §5.2). Plain C++ on OpenCV and the perception library, no framework dependency.
agarre_add_algorithm_library(agarre_grasp_search ALIAS grasp_search
  SOURCES
  src/gripper.cpp
  src/curvature.cpp
  src/grasp_regions.cpp
  src/compatible_regions.cpp
  src/facing_point.cpp
  src/finger_pads.cpp
  src/grasp_evaluation.cpp
  src/object_frame.cpp
  src/grasp_description.cpp
  src/grasp_search.cpp
  src/brute_force_search.cpp
  src/search_summary.cpp
  src/learned_quality.cpp
  PUBLIC agarre::vision_perception opencv_core
  PRIVATE tinyxml2::tinyxml2 opencv_imgproc)
