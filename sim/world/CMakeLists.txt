# The simulated world of a scene (sim_world.hpp): physics, renderer and lock-step clock
# assembled from a scene file. What the sim plugin's components share.
agarre_add_algorithm_library(agarre_sim_world ALIAS sim_world
  SOURCES
  src/sim_world.cpp
  src/object_body.cpp
  src/primitive_meshes.cpp
  PUBLIC agarre::sim_scene agarre::sim_physics agarre::sim_render agarre::sim_geometry agarre::vision_camera
         opencv_core
  PRIVATE agarre::control_calibration opencv_imgproc)
# Where the simulation's data (objects, robots, scenes) is: the source tree's sim/ when it has
# the objects, else the installed data folder. Absolute paths: only in the file that uses them
# (cmake/AgarrePathDefinitions.cmake).
agarre_path_definitions(agarre_sim_world SOURCES src/sim_world.cpp DEFINITIONS
  AGARRE_SIM_SOURCE_DIR="${PROJECT_SOURCE_DIR}/sim"
  AGARRE_SIM_INSTALL_DIR="${CMAKE_INSTALL_FULL_DATADIR}/agarre/sim")
