# B-spline contour representation and tracker (thesis §4.4, §5.3.1; issue 5): automatic set-up
# of a closed approximating B-spline from a contour, RRP coordinates on its samples, and an
# active contour moved by a similarity transform, and the grasp translation through it. Plain C++ on OpenCV, Eigen and the grasp
# search library (k-cosine curvature, grasp description), no framework dependency.
find_package(Eigen3 3.3 REQUIRED NO_MODULE)

agarre_add_algorithm_library(agarre_tracking_bspline ALIAS tracking_bspline
  SOURCES
  src/bspline.cpp
  src/characteristic_points.cpp
  src/polyline_index.cpp
  src/normal_correspondence.cpp
  src/bspline_setup.cpp
  src/bspline_rrp.cpp
  src/similarity.cpp
  src/bspline_tracker.cpp
  src/contour_registration.cpp
  src/spline_cache.cpp
  src/contour_index_cache.cpp
  src/bspline_translator.cpp
  PUBLIC agarre::tracking_translation agarre::grasp_search opencv_core
  PRIVATE Eigen3::Eigen opencv_imgproc)

