# The simulation (docs/design-decisions.md, "Simulation"; issue 7): a Bullet scene with a table, objects made
# from 2D shapes, a URDF arm with a parallel-jaw gripper, and a stereo head rendered offscreen.
#   geometry/    polygons with holes, convex decomposition, extrusion, mass properties (no Bullet)
#   render/      the offscreen renderer (EGL surfaceless, EGL device, OSMesa)
#   physics/     the Bullet world: table, objects, arm (urdfdom -> btMultiBody), gripper, kinematics (KDL)
#   scene/       the scene file (XML) and its random variation
#   components/  the sim plugin (agarre_sim): world, stereo head, arm, gripper, contacts, ground truth
#   objects/     the object library; robots/ the arm's URDF; scenes/ scene files
# The simulated stereo head's calibration comes from the control package (calibration_choice.hpp).
if(NOT TARGET agarre::control_calibration)
  message(STATUS "The control package is not built: the simulation (sim/) is not built")
  return()
endif()
find_package(PkgConfig REQUIRED)
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
set(AGARRE_SIM_ALL_PARTS "geometry;render;physics;scene;world;components;tools" CACHE INTERNAL "The parts of sim/")
set(AGARRE_SIM_PARTS "${AGARRE_SIM_ALL_PARTS}" CACHE STRING
    "Parts of sim/ to build (all by default; a subset for work on one part)")
foreach(part ${AGARRE_SIM_PARTS})
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${part}/CMakeLists.txt)
    add_subdirectory(${part})
  endif()
endforeach()

set(AGARRE_SIM_DIR ${CMAKE_CURRENT_SOURCE_DIR} CACHE INTERNAL "Source folder of the simulation (objects, robots, scenes)")
foreach(data objects robots scenes)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${data})
    install(DIRECTORY ${data}/ DESTINATION ${CMAKE_INSTALL_DATADIR}/agarre/sim/${data})
  endif()
endforeach()
