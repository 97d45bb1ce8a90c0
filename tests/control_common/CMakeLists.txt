# Shared helpers of the control tests and benchmarks: the simulated stereo head's calibration,
# a kinematic plant (an end effector integrating the commanded screw, two cameras on it
# projecting object points), and the grasp scene the closed-loop tests servo on.
add_library(agarre_control_test_support STATIC
  control_scene.cpp
  kinematic_plant.cpp
)
target_include_directories(agarre_control_test_support PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(agarre_control_test_support PUBLIC agarre::control_servo agarre::vision_camera)
# The simulated stereo head's calibration file (an absolute path): only on the file that reads it
# (cmake/AgarrePathDefinitions.cmake).
agarre_path_definitions(agarre_control_test_support SOURCES control_scene.cpp
  DEFINITIONS AGARRE_SIM_STEREO_HEAD_CALIBRATION="${AGARRE_SIM_STEREO_HEAD_CALIBRATION}")
agarre_set_warnings(agarre_control_test_support)

# ViSP 3.5 (Debian's libvisp-dev) as the control law's peer, when installed. Its headers are not
# C++20-clean with g++ 12, so the wrapper is a C++17 library with an Eigen-only interface.
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(VISP QUIET COMPONENTS visp_core visp_visual_features visp_vs)
if(VISP_FOUND)
  add_library(agarre_control_visp_reference STATIC visp_reference.cpp)
  set_target_properties(agarre_control_visp_reference PROPERTIES CXX_STANDARD 17 CXX_STANDARD_REQUIRED ON)
  target_include_directories(agarre_control_visp_reference PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
  target_include_directories(agarre_control_visp_reference SYSTEM PRIVATE ${VISP_INCLUDE_DIRS})
  target_link_libraries(agarre_control_visp_reference PUBLIC Eigen3::Eigen PRIVATE ${VISP_LIBRARIES})
  agarre_set_warnings(agarre_control_visp_reference)
else()
  message(STATUS "ViSP not found: the control law's peer test and benchmark against ViSP are not built "
                 "(apt install libvisp-dev)")
endif()
