# Synthetic stereo views (thesis §4.1, eqs. 4.14-4.15): the exact images of a planar object lying
# parallel to the image planes, for examples, tests and benchmarks before the simulator exists.
# A plain library: no framework dependency.
add_library(agarre_vision_synthetic STATIC
  src/silhouette.cpp
  src/planar_view.cpp
  src/simulated_stereo_head.cpp
)
add_library(agarre::vision_synthetic ALIAS agarre_vision_synthetic)
target_include_directories(agarre_vision_synthetic
  PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>)
target_link_libraries(agarre_vision_synthetic
  PUBLIC agarre::vision_camera opencv_core
  PRIVATE opencv_imgproc opencv_imgcodecs)
set_target_properties(agarre_vision_synthetic PROPERTIES
  POSITION_INDEPENDENT_CODE ON
  CXX_VISIBILITY_PRESET hidden
  VISIBILITY_INLINES_HIDDEN ON)
# Linked into plugins built with -fno-gnu-unique (see plugins/vision/camera/CMakeLists.txt).
if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
  target_compile_options(agarre_vision_synthetic PRIVATE -fno-gnu-unique)
endif()
agarre_set_warnings(agarre_vision_synthetic)
