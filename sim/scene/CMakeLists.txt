# The scene file and its random variation (docs/sim.md "Scene file"). Reads XML with tinyxml2;
# links the framework only for its diagnostics helpers ("did you mean").
agarre_add_algorithm_library(agarre_sim_scene ALIAS sim_scene
  SOURCES
  src/xml_reader.cpp
  src/scene_file.cpp
  src/scene_variation.cpp
  PUBLIC Eigen3::Eigen tinyxml2::tinyxml2
  PRIVATE agarre::framework)
