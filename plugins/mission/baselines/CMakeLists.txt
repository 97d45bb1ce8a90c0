# Baseline grasps for the grasp campaign (issue 8, "compares ... with two baselines fed the
# same images"): a naive grasp across the minimum-inertia axis at the centroid, and an antipodal
# sampler scored by force closure. A framework-free library (agarre::grasp_baselines) and a small
# plugin (agarre_baseline, component baseline.grasp) whose grasp port is grasp.search's, so an
# XML task variant swaps it for the thesis's grasp search and tracking
# (behaviors/grasp_approach_baseline.xml here, put in the mission by tasks/grasp_mission_baseline_floating.xml).
agarre_add_algorithm_library(agarre_grasp_baselines ALIAS grasp_baselines
  SOURCES
  src/contour_normals.cpp
  src/naive_grasp.cpp
  src/antipodal_grasp.cpp
  src/baseline_selection.cpp
  PUBLIC agarre::grasp_search opencv_core opencv_imgproc)

agarre_add_plugin(agarre_baseline SOURCES components/plugin.cpp components/baseline_grasp.cpp
  LINK agarre::grasp_baselines agarre::grasp_ports agarre::vision_ports)
