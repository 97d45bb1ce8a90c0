add_subdirectory(core)
add_subdirectory(demo)
add_subdirectory(test)  # fault injection (docs/reliability.md)
add_subdirectory(sequencing)  # thesis §7.3: the mission sequencer and the behavior arbiter
# The vision package needs more of OpenCV (videoio, highgui) than the framework; it can be
# left out with -DAGARRE_WITH_VISION=OFF on a machine without them.
if(AGARRE_WITH_VISION)
  add_subdirectory(vision)
endif()
# The grasp package (thesis ch. 5) builds on the vision package's object descriptions.
if(AGARRE_WITH_GRASP AND AGARRE_WITH_VISION)
  add_subdirectory(grasp)
endif()
# The tracking package (thesis §4.4, §5.3, §5.4) builds on the grasp package.
if(AGARRE_WITH_TRACKING AND AGARRE_WITH_GRASP AND AGARRE_WITH_VISION)
  add_subdirectory(tracking)
endif()
# The control package (thesis ch. 6: target generation, visual-servoing control law).
if(AGARRE_WITH_CONTROL AND AGARRE_WITH_VISION)
  add_subdirectory(control)
endif()
# The mission package (issue 8: pre-position, final close, lift and verify, the safety guard) builds on the control and grasp packages.
if(AGARRE_WITH_CONTROL AND AGARRE_WITH_GRASP AND AGARRE_WITH_VISION)
  add_subdirectory(mission)
endif()
