add_subdirectory(core)
add_subdirectory(demo)
# The vision package (issue 3) is work in progress: built only on request until it is done.
if(AGARRE_WITH_VISION)
  add_subdirectory(vision)
endif()
