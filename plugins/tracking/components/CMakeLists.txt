# The tracking plugin: the grasp tracking filter (thesis §5.4, algorithm 5.2), the external
# (stereo) grasp tracking and the B-spline tracker. Each source file holds one component.
file(GLOB tracking_component_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
agarre_add_plugin(agarre_tracking SOURCES ${tracking_component_sources}
  LINK agarre::tracking_translation agarre::tracking_bspline agarre::grasp_ports agarre::grasp_search
       agarre::vision_ports agarre::vision_camera agarre::vision_synthetic)
# search_parameters.hpp, shared with grasp.search.
target_include_directories(agarre_tracking PRIVATE ${CMAKE_CURRENT_SOURCE_DIR} ${PROJECT_SOURCE_DIR}/plugins/grasp/components)
