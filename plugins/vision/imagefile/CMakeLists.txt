# Reading image files with the size checked before decoding (issue 17: a small PNG may declare
# 30000 x 30000 pixels). A plain library: no framework dependency; the simulator's object
# loader uses it too.
agarre_add_algorithm_library(agarre_vision_image_file ALIAS vision_image_file
  SOURCES src/image_header.cpp src/read_image.cpp
  PUBLIC opencv_core
  PRIVATE opencv_imgcodecs)
