# Port type of the control package: the target of the grasp execution, from the target
# generator to the visual servo (and into recordings). Header-only; the one place that joins
# the control libraries to the framework, so that the libraries themselves stay framework-free.
add_library(agarre_control_ports INTERFACE)
add_library(agarre::control_ports ALIAS agarre_control_ports)
target_include_directories(agarre_control_ports INTERFACE $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>)
target_link_libraries(agarre_control_ports INTERFACE agarre::framework agarre::control_servo)
