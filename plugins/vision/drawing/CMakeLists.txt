# Data viewers' drawing (thesis §6.6): annotation layers on images, side-by-side composition
# of the stereo pair, and a sink writing frames to PNG files, a video and a window. Plain C++
# on OpenCV, no framework dependency.
add_library(agarre_vision_drawing STATIC
  src/drawing.cpp
  src/side_by_side.cpp
  src/frame_sink.cpp
)
add_library(agarre::vision_drawing ALIAS agarre_vision_drawing)
set_target_properties(agarre_vision_drawing PROPERTIES POSITION_INDEPENDENT_CODE ON)
target_include_directories(agarre_vision_drawing PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>)
target_compile_features(agarre_vision_drawing PUBLIC cxx_std_20)
target_link_libraries(agarre_vision_drawing
  PUBLIC opencv_core opencv_imgproc agarre::vision_perception
  PRIVATE opencv_imgcodecs opencv_videoio opencv_highgui)
agarre_set_warnings(agarre_vision_drawing)
