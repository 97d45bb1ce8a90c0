# Primary visual perception (thesis §4.2, §4.5): binarization, object extraction, silhouette
# moments and object selection. Plain C++ on OpenCV, no framework dependency.
agarre_add_algorithm_library(agarre_vision_perception ALIAS vision_perception
  SOURCES
  src/image_checks.cpp
  src/binarizer.cpp
  src/histogram_valley_binarizer.cpp
  src/otsu_binarizer.cpp
  src/adaptive_binarizer.cpp
  src/contour.cpp
  src/contour_smoother.cpp
  src/silhouette_moments.cpp
  src/object_description.cpp
  src/object_extractor.cpp
  src/object_selection.cpp
  src/run_moments.cpp
  PUBLIC opencv_core opencv_imgproc)
