# The mission's motion algorithms (issue 8): tool motions by screws, the final-close grasp plan and
# descent (issue 24), the workspace guard. No framework dependency.
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
agarre_add_algorithm_library(agarre_mission_motion ALIAS mission_motion
  SOURCES src/tcp_motion.cpp src/grasp_plan.cpp src/descent.cpp src/workspace_guard.cpp src/stillness.cpp
  PUBLIC Eigen3::Eigen)
