# The control plugin: the target generator of thesis §6.4 and the visual-servoing control law of
# §6.5 as filters. Each source file holds one component; the algorithms are in ../servo and
# ../target.
file(GLOB control_component_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
agarre_add_plugin(agarre_control SOURCES ${control_component_sources}
  LINK agarre::control_ports agarre::control_target agarre::control_servo agarre::control_calibration
       agarre::grasp_ports agarre::vision_ports agarre::vision_camera agarre::text)
target_include_directories(agarre_control PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
