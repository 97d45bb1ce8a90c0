# The stereo-head calibration of the control components and tools: the file a parameter or an
# option names, or the simulated head. The simulated head's file
# (plugins/vision/camera/data/sim_stereo_head.xml) is compiled in as text, so that an installed
# plugin or tool needs no source tree; editing the file re-runs CMake.
set(sim_calibration_file ${AGARRE_SIM_STEREO_HEAD_CALIBRATION})
if(NOT sim_calibration_file OR NOT EXISTS ${sim_calibration_file})
  message(FATAL_ERROR "control: the simulated head's calibration (AGARRE_SIM_STEREO_HEAD_CALIBRATION) is not known; "
                      "the vision package must be added before the control package")
endif()
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${sim_calibration_file})
file(READ ${sim_calibration_file} AGARRE_SIM_CALIBRATION_XML)
# The header names its source file relative to the source tree: the same header text in every
# clone, which the compiler cache's direct mode needs for a hit (cmake/AgarrePathDefinitions.cmake).
file(RELATIVE_PATH sim_calibration_file_in_tree ${PROJECT_SOURCE_DIR} ${sim_calibration_file})
set(generated ${CMAKE_CURRENT_BINARY_DIR}/generated)
configure_file(simulated_calibration_xml.hpp.in ${generated}/agarre/control/simulated_calibration_xml.hpp @ONLY)

add_library(agarre_control_calibration INTERFACE)
add_library(agarre::control_calibration ALIAS agarre_control_calibration)
target_include_directories(agarre_control_calibration INTERFACE
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include> $<BUILD_INTERFACE:${generated}>)
target_link_libraries(agarre_control_calibration INTERFACE agarre::vision_camera)
