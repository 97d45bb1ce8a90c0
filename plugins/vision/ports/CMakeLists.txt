# Port types of the vision package: how object descriptions travel between components (and
# into recordings). Header-only; the one place that joins the perception library to the
# framework, so that the library itself stays framework-free.
add_library(agarre_vision_ports INTERFACE)
add_library(agarre::vision_ports ALIAS agarre_vision_ports)
target_include_directories(agarre_vision_ports INTERFACE $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>)
target_link_libraries(agarre_vision_ports INTERFACE agarre::framework agarre::vision_perception)
