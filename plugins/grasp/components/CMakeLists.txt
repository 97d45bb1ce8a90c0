# The grasp plugin: the grasp search of thesis §5.2 as a filter, and the grasp viewer
# (figures 5.7, 5.10). Each source file holds one component.
file(GLOB grasp_component_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
agarre_add_plugin(agarre_grasp SOURCES ${grasp_component_sources}
  LINK agarre::grasp_ports agarre::grasp_search agarre::grasp_drawing agarre::vision_ports agarre::vision_drawing)
target_include_directories(agarre_grasp PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
