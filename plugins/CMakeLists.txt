add_subdirectory(core)
add_subdirectory(demo)
# The vision package needs more of OpenCV (videoio, highgui) than the framework; it can be
# left out with -DAGARRE_WITH_VISION=OFF on a machine without them.
if(AGARRE_WITH_VISION)
  add_subdirectory(vision)
endif()
# The grasp package (thesis ch. 5) builds on the vision package's object descriptions.
if(AGARRE_WITH_GRASP AND AGARRE_WITH_VISION)
  add_subdirectory(grasp)
endif()
# The tracking package (issue 5) is work in progress: built only on request until it is done.
if(AGARRE_WITH_TRACKING AND AGARRE_WITH_GRASP AND AGARRE_WITH_VISION)
  add_subdirectory(tracking)
endif()
