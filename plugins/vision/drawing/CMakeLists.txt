# Data viewers' drawing (thesis §6.6): annotation layers on images, side-by-side composition
# of the stereo pair, and a sink writing frames to PNG files, a video and a window. Plain C++
# on OpenCV, no framework dependency.
agarre_add_algorithm_library(agarre_vision_drawing ALIAS vision_drawing
  SOURCES
  src/drawing.cpp
  src/side_by_side.cpp
  src/frame_sink.cpp
  PUBLIC opencv_core opencv_imgproc agarre::vision_perception
  PRIVATE opencv_imgcodecs opencv_videoio opencv_highgui)
