# Primary visual perception (thesis §4.2, §4.5): binarization, object extraction, silhouette
# moments and object selection. Plain C++ on OpenCV, no framework dependency.
add_library(agarre_vision_perception STATIC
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
)
add_library(agarre::vision_perception ALIAS agarre_vision_perception)
set_target_properties(agarre_vision_perception PROPERTIES POSITION_INDEPENDENT_CODE ON)
target_include_directories(agarre_vision_perception PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>)
target_compile_features(agarre_vision_perception PUBLIC cxx_std_20)
target_link_libraries(agarre_vision_perception PUBLIC opencv_core opencv_imgproc)
agarre_set_warnings(agarre_vision_perception)
