# The control package (thesis chapter 6, issue 6): the visual-servoing control law (§6.3.2,
# §6.5) and the target generator with the landmark segment (§6.4). Algorithm libraries with no
# framework dependency (servo, target); the port type that joins them to the framework (ports);
# the stereo-head calibration the components and tools start from (calibration); the thin
# components (plugin agarre_control) and the off-line landmark command (agarre-landmark).
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
add_subdirectory(servo)
add_subdirectory(target)
add_subdirectory(calibration)
add_subdirectory(tools)
# The components take the grasp package's grasps (grasp.Grasp): built with it.
if(TARGET agarre::grasp_ports)
  add_subdirectory(ports)
  add_subdirectory(components)
else()
  message(STATUS "The grasp package is not built: the control components (plugin agarre_control) are not built")
endif()

# A landmark file for the simulated head (contract test, examples).
set(AGARRE_SIM_LANDMARK ${CMAKE_CURRENT_SOURCE_DIR}/data/sim_landmark.xml CACHE INTERNAL "Landmark file for the simulated stereo head")
install(FILES data/sim_landmark.xml DESTINATION ${CMAKE_INSTALL_DATADIR}/agarre/control)
