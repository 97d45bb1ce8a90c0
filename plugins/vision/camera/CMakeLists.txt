# Stereo head and calibration model (thesis §4.1): intrinsics, stereo head, camera configuration,
# projection and reconstruction, and readers for OpenCV, ROS and agarre calibration files.
# A plain library: no framework dependency.
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(tinyxml2 REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(LIBYAML REQUIRED IMPORTED_TARGET yaml-0.1)

agarre_add_algorithm_library(agarre_vision_camera ALIAS vision_camera
  SOURCES
  src/rigid_transform.cpp
  src/intrinsics.cpp
  src/camera_configuration.cpp
  src/stereo_head.cpp
  src/stereo_calibration.cpp
  src/projection.cpp
  src/reconstruction.cpp
  src/calibration_read.cpp
  src/number_format.cpp
  src/diagnostic_sink.cpp
  src/calibration_checks.cpp
  src/filestorage_fields.cpp
  src/calibration_io_opencv.cpp
  src/calibration_io_ros.cpp
  src/calibration_io_xml.cpp
  src/xml_errors.cpp
  src/yaml_syntax.cpp
  PUBLIC Eigen3::Eigen
  PRIVATE agarre::text opencv_core tinyxml2::tinyxml2 PkgConfig::LIBYAML)

# The calibration of the simulated stereo head, for tasks and the simulator.
set(AGARRE_SIM_STEREO_HEAD_CALIBRATION ${CMAKE_CURRENT_SOURCE_DIR}/data/sim_stereo_head.xml
    CACHE INTERNAL "Calibration file of the simulated stereo head")
install(FILES data/sim_stereo_head.xml DESTINATION ${CMAKE_INSTALL_DATADIR}/agarre/calibration)
