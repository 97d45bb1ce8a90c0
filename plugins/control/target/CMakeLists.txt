# The target generator of the grasp execution (thesis §6.4): the landmark segment and its file,
# the off-line landmark procedure (algorithm 6.1), the target grasp and target bounding-box
# models, the feasibility tests and the generator filter (algorithms 6.2-6.4).
# Plain C++ on Eigen, OpenCV and the vision libraries, no framework dependency.
find_package(OpenCV 4 REQUIRED COMPONENTS core imgproc)
find_package(tinyxml2 REQUIRED)

agarre_add_algorithm_library(agarre_control_target ALIAS control_target
  SOURCES
  src/image_border.cpp
  src/landmark_segment.cpp
  src/landmark_file.cpp
  src/template_corners.cpp
  src/landmark_procedure.cpp
  src/target_grasp.cpp
  src/target_bounding_box.cpp
  src/unbounded_reconstruction.cpp
  src/grasp_aligned_box.cpp
  src/target_measurement.cpp
  src/feasibility.cpp
  src/target_generator.cpp
  src/servo_target_from_generator.cpp
  PUBLIC agarre::control_servo agarre::vision_camera agarre::vision_perception Eigen3::Eigen opencv_core
  PRIVATE opencv_imgproc tinyxml2::tinyxml2)
