# Grasp trials for the learned quality (issue 24, thesis §7.3): the physical trial harness (the
# thesis's search on an object's true outline and the scripted grasp at a candidate, shared with
# tests/sim_library_grasp), agarre-grasp-trials that labels candidates by trials, and
# agarre-grasp-quality-fit that fits and evaluates the model. tests/ is configured before
# bench/: the folder is added from tests/grasp_trials when tests are built.
find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(OpenCV 4 REQUIRED COMPONENTS core imgproc)
agarre_add_algorithm_library(agarre_grasp_trials ALIAS grasp_trials
  SOURCES
  src/grasp_trial.cpp
  src/trial_draws.cpp
  src/quality_fit.cpp
  PUBLIC agarre::sim_physics agarre::sim_geometry agarre::sim_world agarre::grasp_search agarre::vision_perception Eigen3::Eigen
  PRIVATE opencv_imgproc)

if(TARGET agarre::campaign_core AND TARGET agarre::campaign_objects)
  add_executable(agarre-grasp-trials src/trial_main.cpp)
  target_link_libraries(agarre-grasp-trials PRIVATE agarre::grasp_trials agarre::campaign_objects CLI11::CLI11)
  agarre_path_definitions(agarre-grasp-trials SOURCES src/trial_main.cpp
    DEFINITIONS AGARRE_GRASP_TRIALS_URDF="${AGARRE_SIM_DIR}/robots/agarre_arm.urdf")
  agarre_set_warnings(agarre-grasp-trials)

  add_executable(agarre-grasp-quality-fit src/fit_main.cpp)
  target_link_libraries(agarre-grasp-quality-fit PRIVATE agarre::grasp_trials agarre::campaign_core CLI11::CLI11)
  agarre_set_warnings(agarre-grasp-quality-fit)
endif()
