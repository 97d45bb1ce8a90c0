# Tests of the object geometry (sim/geometry, thesis §1.2.1): polygon checks, triangulation,
# convex decomposition, collision pieces, mass properties, extrusion, silhouettes, object files
# and the object library in sim/objects/. Linked with Catch2's shared main (agarre_catch_main), not the framework: the library has no framework dependency.
add_executable(agarre_sim_geometry_tests
  shapes.cpp
  polygon_test.cpp
  triangulation_test.cpp
  convex_decomposition_test.cpp
  collision_pieces_test.cpp
  mass_properties_test.cpp
  extrusion_test.cpp
  silhouette_test.cpp
  object_file_test.cpp
  object_library_test.cpp
)
target_link_libraries(agarre_sim_geometry_tests PRIVATE agarre_catch_main agarre::sim_geometry Catch2::Catch2)
# The MPEG-7 silhouettes, the object library (sim/objects) and a scratch folder in the build tree
# (absolute paths): each only on the file that uses it (cmake/AgarrePathDefinitions.cmake).
agarre_path_definitions(agarre_sim_geometry_tests SOURCES silhouette_test.cpp
  DEFINITIONS SIM_GEOMETRY_MPEG7_DIR="${AGARRE_MPEG7_DIR}")
agarre_path_definitions(agarre_sim_geometry_tests SOURCES collision_pieces_test.cpp
  DEFINITIONS SIM_GEOMETRY_COLLISION_MPEG7_DIR="${AGARRE_MPEG7_DIR}"
              SIM_GEOMETRY_COLLISION_OBJECTS_DIR="${PROJECT_SOURCE_DIR}/sim/objects")
agarre_path_definitions(agarre_sim_geometry_tests SOURCES object_library_test.cpp
  DEFINITIONS SIM_GEOMETRY_OBJECTS_DIR="${PROJECT_SOURCE_DIR}/sim/objects")
agarre_path_definitions(agarre_sim_geometry_tests SOURCES object_file_test.cpp
  DEFINITIONS SIM_GEOMETRY_SCRATCH_DIR="${CMAKE_CURRENT_BINARY_DIR}/scratch")
agarre_set_warnings(agarre_sim_geometry_tests)
catch_discover_tests(agarre_sim_geometry_tests TEST_PREFIX "sim geometry: ")
