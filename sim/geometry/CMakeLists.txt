# The geometry of the simulated objects (thesis §1.2.1: "the extrusion of its projected
# silhouette"): polygons with holes, triangulation, convex decomposition, collision pieces with a
# piece budget and an error bound, extrusion, mass properties, silhouette images and object
# files. No Bullet and no OpenGL: the physics and render parts consume its results.
find_package(tinyxml2 REQUIRED)
find_package(OpenCV 4 REQUIRED COMPONENTS core imgproc imgcodecs)

agarre_add_algorithm_library(agarre_sim_geometry ALIAS sim_geometry
  SOURCES
  src/polygon_ops.cpp
  src/polygon_validation.cpp
  src/hole_bridging.cpp
  src/triangulation.cpp
  src/convex_decomposition.cpp
  src/outline_simplification.cpp
  src/segment_grid.cpp
  src/boundary_distance.cpp
  src/collision_pieces.cpp
  src/mass_properties.cpp
  src/extrusion.cpp
  src/silhouette.cpp
  src/number_list.cpp
  src/object_model.cpp
  src/object_file.cpp
  src/object_library.cpp
  PUBLIC Eigen3::Eigen opencv_core opencv_imgproc opencv_imgcodecs tinyxml2::tinyxml2
  PRIVATE agarre::vision_image_file)
