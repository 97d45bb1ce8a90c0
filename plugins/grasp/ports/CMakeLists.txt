# Port types of the grasp package: how the selected grasp and the candidates travel between
# components (and into recordings). Header-only; the one place that joins the grasp-search
# library to the framework, so that the library itself stays framework-free.
add_library(agarre_grasp_ports INTERFACE)
add_library(agarre::grasp_ports ALIAS agarre_grasp_ports)
target_include_directories(agarre_grasp_ports INTERFACE $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>)
target_link_libraries(agarre_grasp_ports INTERFACE agarre::framework agarre::grasp_search agarre::vision_ports)
