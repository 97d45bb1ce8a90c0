# The image-based visual-servoing control law of the grasp execution (thesis §6.3.2, §6.5):
# features, interaction matrices, velocity twist transforms, the thresholded pseudo-inverse,
# the proportional law with smoothing, limits, adaptive gain and status signals.
# Plain C++ on Eigen and the stereo head model, no framework dependency.
agarre_add_algorithm_library(agarre_control_servo ALIAS control_servo
  SOURCES
  src/visual_features.cpp
  src/interaction_matrix.cpp
  src/velocity_twist.cpp
  src/pseudo_inverse.cpp
  src/grasp_line_rotation.cpp
  src/adaptive_gain.cpp
  src/velocity_limits.cpp
  src/servo_monitor.cpp
  src/servo_target.cpp
  src/control_law_params.cpp
  src/control_law.cpp
  PUBLIC agarre::vision_camera Eigen3::Eigen)
