# The vision plugin: sensors (image files, cameras, a synthetic stereo head), the primary
# perception filters, and the viewers. Each source file holds one component or one family
# of interchangeable ones.
file(GLOB vision_component_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
agarre_add_plugin(agarre_vision SOURCES ${vision_component_sources}
  LINK agarre::vision_image_file agarre::vision_ports agarre::vision_perception agarre::vision_camera agarre::vision_synthetic
       agarre::vision_drawing opencv_imgcodecs opencv_videoio opencv_highgui)
target_include_directories(agarre_vision PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
