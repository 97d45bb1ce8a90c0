# The mission plugin: thin components over agarre::mission_motion.
file(GLOB mission_component_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
agarre_add_plugin(agarre_mission SOURCES ${mission_component_sources}
  LINK agarre::mission_motion agarre::control_servo agarre::control_calibration agarre::vision_ports
       agarre::grasp_ports agarre::text)
target_include_directories(agarre_mission PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
