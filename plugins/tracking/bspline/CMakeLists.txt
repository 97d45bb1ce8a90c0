# B-spline contour representation and tracker (thesis §4.4, §5.3.1; issue 5): automatic set-up
# of a closed approximating B-spline from a contour, RRP coordinates on its samples, and an
# active contour moved by a similarity transform. Plain C++ on OpenCV, Eigen and the grasp
# search library (k-cosine curvature, grasp description), no framework dependency.
find_package(Eigen3 3.3 REQUIRED NO_MODULE)

agarre_add_algorithm_library(agarre_tracking_bspline ALIAS tracking_bspline
  SOURCES
  src/bspline.cpp
  src/characteristic_points.cpp
  src/normal_correspondence.cpp
  src/bspline_setup.cpp
  src/bspline_rrp.cpp
  src/similarity.cpp
  src/bspline_tracker.cpp
  PUBLIC agarre::grasp_search opencv_core
  PRIVATE Eigen3::Eigen opencv_imgproc)

# The benchmark is declared in bench/tracking/CMakeLists.txt, which the translation library
# includes; when that folder was not included, it is built from here.
if(AGARRE_BUILD_BENCHMARKS AND NOT TARGET agarre_tracking_bspline_bench)
  find_package(benchmark REQUIRED)
  add_executable(agarre_tracking_bspline_bench ${PROJECT_SOURCE_DIR}/bench/tracking/bspline_bench.cpp)
  target_link_libraries(agarre_tracking_bspline_bench PRIVATE
    agarre::tracking_bspline opencv_imgproc benchmark::benchmark)
  agarre_set_warnings(agarre_tracking_bspline_bench)
endif()
